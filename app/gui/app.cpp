#include "app/gui/app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/base/error.h"
#include "core/samples/procedural_arm.h"
#include "core/mesh/primitives.h"

namespace sk::gui {

// The command table speaks GLFW's key codes and modifier bits.
static_assert(ui::key::enter == GLFW_KEY_ENTER && ui::key::escape == GLFW_KEY_ESCAPE);
static_assert(ui::key::left == GLFW_KEY_LEFT && ui::key::right == GLFW_KEY_RIGHT);
static_assert(ui::key::kp_1 == GLFW_KEY_KP_1 && ui::key::kp_3 == GLFW_KEY_KP_3 && ui::key::kp_7 == GLFW_KEY_KP_7);
static_assert(ui::key::kp_enter == GLFW_KEY_KP_ENTER);
static_assert(ui::key::left_bracket == GLFW_KEY_LEFT_BRACKET && ui::key::right_bracket == GLFW_KEY_RIGHT_BRACKET);
static_assert(ui::key::slash == GLFW_KEY_SLASH);
static_assert('A' == GLFW_KEY_A && 'Z' == GLFW_KEY_Z && '1' == GLFW_KEY_1);
static_assert(ui::kModShift == GLFW_MOD_SHIFT && ui::kModCtrl == GLFW_MOD_CONTROL);

namespace {

// How long an idle loop sleeps when no input arrives (the autosave clock still ticks).
constexpr double kIdleWakeSeconds = 1.0;

void drop_callback(GLFWwindow* window, int count, const char** paths) {
  std::vector<std::string> list(paths, paths + count);
  static_cast<App*>(glfwGetWindowUserPointer(window))->on_drop(list);
}

void key_callback(GLFWwindow* window, int key, int scancode, int action, int mods) {
  (void)scancode;
  static_cast<App*>(glfwGetWindowUserPointer(window))->on_key(key, action, mods);
}

// Every other input only counts as activity (ImGui's backend reads the input itself).
void note_input(GLFWwindow* window) { static_cast<App*>(glfwGetWindowUserPointer(window))->on_input(); }
void cursor_callback(GLFWwindow* window, double, double) { note_input(window); }
void button_callback(GLFWwindow* window, int, int, int) { note_input(window); }
void scroll_callback(GLFWwindow* window, double, double) { note_input(window); }
void char_callback(GLFWwindow* window, unsigned int) { note_input(window); }
void size_callback(GLFWwindow* window, int, int) { note_input(window); }
void refresh_callback(GLFWwindow* window) { note_input(window); }
void focus_callback(GLFWwindow* window, int) { note_input(window); }

// Mesa's software rasterizers (CI, VMs, remote desktops): 4x MSAA multiplies their fill cost.
bool software_renderer() {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string name = renderer ? renderer : "";
  return name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos ||
         name.find("swrast") != std::string::npos;
}

void glfw_error(int code, const char* message) { std::fprintf(stderr, "sculptkit: GLFW error %d: %s\n", code, message); }

// assets/sample_arm.glb next to the executable, in ../share/sculptkit, or in the source tree.
std::string find_bundled_sample(const std::string& executable) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe_dir = fs::canonical(executable, ec).parent_path();
  for (const fs::path& p : {exe_dir / "assets" / "sample_arm.glb",
                            exe_dir / ".." / "share" / "sculptkit" / "assets" / "sample_arm.glb",
                            fs::path(SK_SHADER_DIR) / ".." / "assets" / "sample_arm.glb"})
    if (fs::exists(p, ec)) return p.lexically_normal().string();
  return "";
}

Document sample_document(const std::string& sample) {
  if (sample.rfind("sphere:", 0) == 0) {
    const int n = std::max(2, std::atoi(sample.c_str() + 7));
    Mesh m = make_quad_sphere(n, 10.0);
    Document doc;
    doc.topology = m.topology;
    doc.rest = m.positions;
    Positions squashed = m.positions;
    for (int i = 0; i < squashed.rows(); ++i)
      if (squashed(i, 1) > 3) squashed(i, 1) = 3 + 0.3 * (squashed(i, 1) - 3);  // a dent to fix
    doc.add_sculpt("squashed", squashed);
    return doc;
  }
  return make_sample_document(ArmParams{});
}

}  // namespace

App::App(AppOptions options)
    : options_(std::move(options)), recovery_(ui::default_recovery_path(), options_.autosave_seconds) {
  try {
    recent_.load(ui::config_dir() + "/recent.txt");
  } catch (const std::exception& e) {
    status(e.what());
  }
  init_window();
  bind_commands();
  Document doc;
  bool loaded = false;
  if (!options_.file.empty()) {
    try {
      const auto started = std::chrono::steady_clock::now();
      doc = load_document(options_.file);
      stats_.opened(options_.file, started, std::chrono::steady_clock::now());
      recent_.add(options_.file);
      loaded = true;
    } catch (const std::exception& e) {
      show_error(e.what());
    }
  }
  if (!loaded) {
    const std::string bundled = find_bundled_sample(options_.executable);
    if (options_.sample.empty() && !bundled.empty()) {
      try {
        doc = load_document(bundled);
        doc.path.clear();  // the bundled sample is never overwritten: Save asks for a name
        loaded = true;
      } catch (const std::exception& e) {
        status(e.what());
      }
    }
    if (!loaded) doc = sample_document(options_.sample);
  }
  const int start_sculpt = options_.sculpt.empty() ? -1 : doc.find_sculpt(options_.sculpt);
  if (!options_.sculpt.empty() && start_sculpt < 0)
    show_error(options_.file + ": has no sculpt named '" + options_.sculpt + "'");
  set_document(std::move(doc), "");
  if (start_sculpt >= 0) session_->set_active_sculpt(start_sculpt);
  if (options_.view == "side") viewport_->camera().set_preset(ui::ViewPreset::right);
  if (options_.view == "top") viewport_->camera().set_preset(ui::ViewPreset::top);
  if (options_.screenshot.empty() && recovery_.exists()) dialogs_.offer_recovery();
}

App::~App() {
  tool_.cancel();
  transfer_.release();
  viewport_.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void App::init_window() {
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) throw Error("display", "cannot initialise GLFW (is DISPLAY set?)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  window_ = glfwCreateWindow(options_.width, options_.height, "sculptkit", nullptr, nullptr);
  if (!window_) throw Error("display", "cannot create an OpenGL 3.3 core window");
  glfwMakeContextCurrent(window_);
  if (software_renderer()) {
    glfwDestroyWindow(window_);
    glfwWindowHint(GLFW_SAMPLES, 0);
    window_ = glfwCreateWindow(options_.width, options_.height, "sculptkit", nullptr, nullptr);
    if (!window_) throw Error("display", "cannot create an OpenGL 3.3 core window");
    glfwMakeContextCurrent(window_);
  }
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, drop_callback);
  glfwSetKeyCallback(window_, key_callback);  // installed first: the ImGui backend chains it
  glfwSetCursorPosCallback(window_, cursor_callback);
  glfwSetMouseButtonCallback(window_, button_callback);
  glfwSetScrollCallback(window_, scroll_callback);
  glfwSetCharCallback(window_, char_callback);
  glfwSetFramebufferSizeCallback(window_, size_callback);
  glfwSetWindowRefreshCallback(window_, refresh_callback);
  glfwSetWindowFocusCallback(window_, focus_callback);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // fixed layout, no imgui.ini next to the user's files
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.f;
  style.FrameRounding = 3.f;
  style.GrabRounding = 3.f;
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.13f, 0.135f, 0.145f, 0.97f);
  style.Colors[ImGuiCol_Header] = ImVec4(0.85f, 0.45f, 0.15f, 0.45f);
  style.Colors[ImGuiCol_HeaderHovered] = ImVec4(0.85f, 0.45f, 0.15f, 0.65f);
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  viewport_ = std::make_unique<Viewport>(render::find_shader_dir(options_.executable));
}

bool App::working() const {
  return tool_.busy() || tool_.precomputing() || stats_.awaiting_solve() || transfer_.running() ||
         stroke_.painting() || stroke_.navigating() || pose_.playing() || !options_.screenshot.empty();
}

int App::run() {
  while (!quit_) {
    // Nothing to show that is not on screen already: sleep until input (or the autosave clock).
    const bool after_idle = stats_.settle(working());
    if (after_idle) glfwWaitEventsTimeout(kIdleWakeSeconds);
    if (glfwWindowShouldClose(window_)) {
      glfwSetWindowShouldClose(window_, GLFW_FALSE);
      request({ui::PendingAction::quit, ""});
    }
    const auto t0 = std::chrono::steady_clock::now();
    frame();
    const auto t1 = std::chrono::steady_clock::now();
    glfwSwapBuffers(window_);
    stats_.frame_done(t0, t1, after_idle);
    if (const std::string line = stats_.presented(); !line.empty()) status(line);
    // Let a few frames settle (fonts, layout) and wait for queued solves, then capture.
    if (!options_.screenshot.empty() && stats_.frame_index() >= 6 && !tool_.busy()) quit_ = true;
  }
  recovery_.remove();  // clean exit: nothing to recover
  try {
    recent_.save(ui::config_dir() + "/recent.txt");
  } catch (const std::exception&) {
  }
  if (options_.print_stats) {
    if (const std::string line = stats_.summary(session_->num_vertices()); !line.empty())
      std::printf("%s\n", line.c_str());
  }
  return 0;
}

void App::frame() {
  glfwPollEvents();
  keys_.begin_frame();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  const ImGuiIO& io = ImGui::GetIO();

  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(window_, &fb_w, &fb_h);
  const float menu_h = ImGui::GetFrameHeight();

  poll_workers();
  if (pose_.update(*session_)) viewport_->shown_changed();
  const bool transfer_preview = transfer_.previewing();
  viewport_->place(kPanelWidth, menu_h, std::max(1.0, double(io.DisplaySize.x) - kPanelWidth),
                   std::max(1.0, double(io.DisplaySize.y) - menu_h - kStatusHeight), transfer_preview);
  if (!transfer_preview)
    stroke_.update_picker(*session_, viewport_->shown_version(),
                          [this](Positions& scratch) -> const Positions& { return shown_positions(scratch); });
  handle_viewport_input();
  handle_shortcuts();
  draw_ui();
  if (tool_panel_.resolve_live(*session_, tool_, pose_.posed())) note_solve_request();
  autosave_tick(false);

  ImGui::Render();
  // The dialog may have closed (Accept, Back) while drawing the UI.
  const bool show_pair = transfer_.previewing();
  glViewport(0, 0, fb_w, fb_h);
  glClearColor(0.12f, 0.12f, 0.13f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (show_pair)
    viewport_->render_transfer(window_, transfer_);
  else
    viewport_->render(window_, *session_, shown_preview());
  if (!options_.screenshot.empty() && stats_.frame_index() >= 5 && !tool_.busy()) {
    // The whole window, as a person sees it.
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    try {
      render::write_framebuffer_png(options_.screenshot, 0, 0, fb_w, fb_h);
      std::printf("sculptkit: wrote %s\n", options_.screenshot.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sculptkit: error: %s\n", e.what());
    }
    options_.screenshot.clear();
    quit_ = true;
    return;
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void App::poll_workers() {
  if (tool_.poll()) {
    viewport_->shown_changed();
    stats_.solved(tool_.last_solve_ms(), tool_.busy());
    char line[160];
    std::snprintf(line, sizeof line, "%s solved in %.1f ms (%s)", ui::tool_name(tool_.kind()),
                  tool_.last_solve_ms(), tool_.last_note().c_str());
    status(line);
  }
  if (!tool_.last_error().empty()) {
    show_error(tool_.last_error());
    tool_.cancel();
    viewport_->shown_changed();
  }
  if (const auto line = transfer_.poll()) status(*line);
}

const Positions* App::shown_preview() const { return tool_.preview() ? &*tool_.preview() : pose_.posed(); }

const Positions& App::shown_positions(Positions& scratch) const {
  return session_->shown_positions(shown_preview(), scratch);
}

void App::frame_view() {
  Positions scratch;
  viewport_->frame(shown_positions(scratch), session_->selection());
}

std::string App::part_of_vertex(int v) const {
  const std::vector<Part>& parts = session_->parts();
  if (parts.size() < 2) return "";  // one mesh: nothing to tell apart
  for (const Part& part : parts)
    if (v >= part.first_vertex && v < part.first_vertex + part.vertex_count) return part.node;
  return "";
}

// In a scene, the status names the part the stroke started on and the selection's size.
void App::report_stroke() {
  if (stroke_.part().empty()) return;
  const VertexWeights& selection = session_->selection();
  const long selected = (selection.array() > 0).count();
  status("painted on part '" + stroke_.part() + "': " + std::to_string(selected) + " vertices selected");
}

void App::handle_viewport_input() {
  const ImGuiIO& io = ImGui::GetIO();
  const Viewport& vp = *viewport_;
  const double lx = io.MousePos.x - vp.x(), ly = io.MousePos.y - vp.y();
  ui::PointerInput input;
  input.window_x = io.MousePos.x;
  input.window_y = io.MousePos.y;
  input.in_viewport = lx >= 0 && ly >= 0 && lx < vp.width() && ly < vp.height() && !io.WantCaptureMouse;
  // In the side-by-side preview both halves share one camera: map the cursor into its half.
  input.can_paint = !transfer_.previewing();
  input.x = input.can_paint ? lx : std::fmod(lx, vp.width() / 2);
  input.y = ly;
  for (int button = 0; button < 3; ++button) {
    input.clicked[button] = ImGui::IsMouseClicked(button);
    input.down[button] = ImGui::IsMouseDown(button);
  }
  input.alt = io.KeyAlt;
  input.ctrl = io.KeyCtrl;
  input.shift = io.KeyShift;
  input.wheel = io.MouseWheel;
  const bool stroke_ended = stroke_.handle(
      input, viewport_->camera(), *session_,
      [this](Positions& scratch) -> const Positions& { return shown_positions(scratch); },
      [this](int v) { return part_of_vertex(v); });
  if (stroke_ended) report_stroke();
}

void App::on_key(int key, int action, int mods) {
  stats_.on_input();
  if (action == GLFW_PRESS || action == GLFW_REPEAT) keys_.pressed(key, mods);
}

void App::handle_shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
  for (const ui::KeyQueue::Press& press : keys_.frame_presses()) commands_.handle_key(press.key, press.mods);
}

void App::autosave_tick(bool force) {
  if (!options_.screenshot.empty() || dialogs_.offering_recovery()) return;
  if (const std::string failure = recovery_.tick(*session_, stats_.seconds(), force); !failure.empty())
    status("autosave failed: " + failure);  // retried at the next interval, not every frame
}

void App::on_drop(const std::vector<std::string>& paths) {
  stats_.on_input();
  if (paths.empty()) return;
  if (transfer_.take_drop(paths)) return;
  request({ui::PendingAction::open_file, paths[0]});
}

}  // namespace sk::gui
