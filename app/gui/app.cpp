#include "app/gui/app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/gui/gl_matrix.h"
#include "core/base/error.h"
#include "core/io/gltf/gltf.h"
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
    doc.sculpts.push_back({"squashed", squashed});
    return doc;
  }
  return make_sample_document(ArmParams{});
}

}  // namespace

App::App(AppOptions options) : options_(std::move(options)) {
  start_time_ = std::chrono::steady_clock::now();
  recovery_path_ = ui::default_recovery_path();
  autosave_ = ui::AutosaveClock(options_.autosave_seconds);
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
      doc = load_document(options_.file);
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
  if (options_.view == "side") camera_.set_preset(ui::ViewPreset::right);
  if (options_.view == "top") camera_.set_preset(ui::ViewPreset::top);
  offer_recovery_ = options_.screenshot.empty() && std::filesystem::exists(recovery_path_);
}

App::~App() {
  tool_.cancel();
  transfer_.release();
  view_.reset();
  programs_.reset();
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

  shader_dir_ = render::find_shader_dir(options_.executable);
  programs_ = std::make_unique<render::MeshPrograms>(shader_dir_);
  view_ = std::make_unique<GlMeshView>();
}

double App::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
}

bool App::working() const {
  return tool_.busy() || tool_.precomputing() || request_pending_latency_ || transfer_.running() ||
         painting_ || navigating_ || pose_.playing() || !options_.screenshot.empty();
}

int App::run() {
  auto last_start = std::chrono::steady_clock::now();
  while (!quit_) {
    // Nothing to show that is not on screen already: sleep until input (or the autosave clock).
    // A few frames after each input let ImGui settle hover and animation state.
    if (working() || input_events_ > 0) quiet_frames_ = 0;
    else ++quiet_frames_;
    input_events_ = 0;
    if (quiet_frames_ > kSettleFrames) glfwWaitEventsTimeout(kIdleWakeSeconds);
    if (glfwWindowShouldClose(window_)) {
      glfwSetWindowShouldClose(window_, GLFW_FALSE);
      request({ui::PendingAction::quit, ""});
    }
    const auto t0 = std::chrono::steady_clock::now();
    const bool after_idle = quiet_frames_ > kSettleFrames;
    frame();
    const auto t1 = std::chrono::steady_clock::now();
    glfwSwapBuffers(window_);
    frame_work_ms_ = std::chrono::duration<double, std::milli>(t1 - t0).count();
    frame_history_.push_back(frame_work_ms_);
    // Whole frame including the swap (where a software rasterizer does most of its work); the
    // first frame after sleeping would count the sleep.
    if (!after_idle && frame_index_ > 0)
      frame_interval_history_.push_back(std::chrono::duration<double, std::milli>(t0 - last_start).count());
    last_start = t0;
    ++frame_index_;
    if (!options_.screenshot.empty()) {
      // Let a few frames settle (fonts, layout) and wait for queued solves, then capture.
      if (frame_index_ >= 6 && !tool_.busy()) {
        quit_ = true;
      }
    }
  }
  std::error_code ec;
  std::filesystem::remove(recovery_path_, ec);  // clean exit: nothing to recover
  try {
    recent_.save(ui::config_dir() + "/recent.txt");
  } catch (const std::exception&) {
  }
  if (options_.print_stats && !frame_history_.empty()) {
    auto median = [](std::vector<double> v) {
      if (v.empty()) return 0.0;
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    std::printf("stats: vertices %d, frames %zu, median frame work %.2f ms, median frame interval "
                "%.2f ms, median solve %.2f ms, median live latency %.2f ms (%zu solves)\n",
                session_->num_vertices(), frame_history_.size(), median(frame_history_),
                median(frame_interval_history_),
                median({solve_ms_history_.begin(), solve_ms_history_.end()}),
                median({latency_ms_history_.begin(), latency_ms_history_.end()}),
                latency_ms_history_.size());
  }
  return 0;
}

void App::frame() {
  glfwPollEvents();
  frame_keys_.clear();
  frame_keys_.swap(key_presses_);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  const ImGuiIO& io = ImGui::GetIO();

  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(window_, &fb_w, &fb_h);
  const float menu_h = ImGui::GetFrameHeight();
  vp_x_ = kPanelWidth;
  vp_y_ = menu_h;
  vp_w_ = std::max(1.0, double(io.DisplaySize.x) - kPanelWidth);
  vp_h_ = std::max(1.0, double(io.DisplaySize.y) - menu_h - kStatusHeight);

  poll_workers();
  if (pose_.update(*session_)) ++preview_version_;
  if (!transfer_.previewing()) {
    camera_.width = vp_w_;
    camera_.height = vp_h_;
    update_picking();
    handle_viewport_input();
  } else {
    camera_.width = vp_w_ / 2;
    camera_.height = vp_h_;
    handle_viewport_input();
  }
  handle_shortcuts();
  draw_ui();
  // One live solve per frame for whatever changed the selection (strokes, shortcuts, menus).
  if (live_resolve_.tick(*session_, tool_, settings_, pose_.posed())) note_solve_request();
  autosave_tick(false);

  ImGui::Render();
  // The dialog may have closed (Accept, Back) while drawing the UI.
  const bool show_pair = transfer_.previewing();
  glViewport(0, 0, fb_w, fb_h);
  glClearColor(0.12f, 0.12f, 0.13f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (show_pair)
    render_transfer_viewports();
  else
    render_viewports();
  if (!options_.screenshot.empty() && frame_index_ >= 5 && !tool_.busy()) {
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
    ++preview_version_;
    solve_ms_history_.push_back(tool_.last_solve_ms());
    if (request_pending_latency_) {
      latency_ms_history_.push_back(std::chrono::duration<double, std::milli>(
                                        std::chrono::steady_clock::now() - last_request_time_)
                                        .count());
      if (!tool_.busy()) request_pending_latency_ = false;
    }
    char line[160];
    std::snprintf(line, sizeof line, "%s solved in %.1f ms (%s)", ui::tool_name(tool_.kind()),
                  tool_.last_solve_ms(), tool_.last_note().c_str());
    status(line);
  }
  if (!tool_.last_error().empty()) {
    show_error(tool_.last_error());
    tool_.cancel();
    ++preview_version_;
  }
  if (const auto line = transfer_.poll()) status(*line);

}

const Positions& App::shown_positions(Positions& scratch) const {
  const Positions* shape = tool_.preview() ? &*tool_.preview() : pose_.posed();
  return session_->shown_positions(shape, scratch);
}

App::FramebufferScale App::framebuffer_scale() const {
  FramebufferScale fb;
  int win_w = 0;
  glfwGetFramebufferSize(window_, &fb.width, &fb.height);
  glfwGetWindowSize(window_, &win_w, &fb.window_height);
  fb.scale = win_w > 0 ? double(fb.width) / win_w : 1.0;
  return fb;
}

void App::place_viewport(const FramebufferScale& fb, double x, double w, int trim) const {
  const int px = static_cast<int>(x * fb.scale);
  const int py = static_cast<int>((fb.window_height - vp_y_ - vp_h_) * fb.scale);
  const int pw = static_cast<int>(w * fb.scale) - trim, ph = static_cast<int>(vp_h_ * fb.scale);
  glViewport(px, py, pw, ph);
  glEnable(GL_SCISSOR_TEST);
  glScissor(px, py, pw, ph);
  programs_->draw_background();
}

void App::render_viewports() {
  const FramebufferScale fb = framebuffer_scale();
  place_viewport(fb, vp_x_, vp_w_, 0);
  ui::sync_view(*session_, tool_.preview() ? &*tool_.preview() : pose_.posed(), preview_version_, heat_map_,
                view_->sync, *view_);
  const auto view = to_gl(camera_.view());
  const auto projection = to_gl(camera_.projection());
  render::DrawOptions options = draw_;
  options.show_heat = heat_map_;
  view_->renderer.draw(*programs_, view.data(), projection.data(), options);
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, fb.width, fb.height);
}

void App::render_transfer_viewports() {
  const FramebufferScale fb = framebuffer_scale();
  const double half = vp_w_ / 2;
  transfer_.render(*programs_, camera_, half, vp_h_, draw_,
                   [&](int side) { place_viewport(fb, vp_x_ + side * half, half, side == 0 ? 2 : 0); });
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, fb.width, fb.height);
}

void App::update_picking() {
  const std::uint64_t shape = session_->shape_version();
  Positions scratch;
  if (!picker_) {
    picker_ = std::make_unique<RayCaster>(session_->document().topology, shown_positions(scratch));
  } else if (shape != picker_shape_version_ || preview_version_ != picker_preview_version_) {
    picker_->refit(shown_positions(scratch));
  } else {
    return;
  }
  picker_shape_version_ = shape;
  picker_preview_version_ = preview_version_;
}

void App::frame_view() {
  Positions scratch;
  const Positions& p = shown_positions(scratch);
  const VertexWeights& sel = session_->selection();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  bool any = false;
  for (int i = 0; i < p.rows(); ++i) {
    if (sel[i] > 0) {
      lo = lo.cwiseMin(p.row(i).transpose());
      hi = hi.cwiseMax(p.row(i).transpose());
      any = true;
    }
  }
  if (!any) {
    lo = p.colwise().minCoeff().transpose();
    hi = p.colwise().maxCoeff().transpose();
  }
  camera_.width = vp_w_;
  camera_.height = vp_h_;
  camera_.frame(0.5 * (lo + hi), std::max(0.5 * (hi - lo).norm(), 1e-3));
  // The framed world box and the viewport, so scripts can tell where the parts are drawn.
  std::printf("sculptkit: framed %s box min (%.6g, %.6g, %.6g) max (%.6g, %.6g, %.6g) in viewport %gx%g+%g+%g\n",
              any ? "selection" : "mesh", lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z(), vp_w_, vp_h_, vp_x_, vp_y_);
  std::fflush(stdout);
}

std::string App::part_of_vertex(int v) const {
  const std::vector<GltfPartInfo> parts = gltf_parts(session_->document());
  if (parts.size() < 2) return "";  // one mesh: nothing to tell apart
  for (const GltfPartInfo& part : parts)
    if (v >= part.first_vertex && v < part.first_vertex + part.vertex_count) return part.node;
  return "";
}

void App::pick_part_under_cursor() {
  if (!hover_hit_) return;
  const std::vector<int> part_of = vertex_parts(session_->parts(), session_->num_vertices());
  if (const int p = part_of[static_cast<size_t>(hover_hit_->vertex)]; p >= 0) picked_part_ = p;
}

void App::report_parts() {
  const std::vector<Part>& parts = session_->parts();
  const ui::PartsState& state = session_->parts_state();
  std::string hidden, locked;
  for (size_t p = 0; p < parts.size(); ++p) {
    if (state.hidden[p]) hidden += (hidden.empty() ? "" : ", ") + parts[p].node;
    if (state.locked[p]) locked += (locked.empty() ? "" : ", ") + parts[p].node;
  }
  status("parts: hidden " + (hidden.empty() ? std::string("none") : hidden) + "; locked " +
         (locked.empty() ? std::string("none") : locked));
}

// In a scene, the status names the part the stroke started on and the selection's size.
void App::report_stroke() {
  if (stroke_part_.empty()) return;
  const VertexWeights& selection = session_->selection();
  const long selected = (selection.array() > 0).count();
  status("painted on part '" + stroke_part_ + "': " + std::to_string(selected) + " vertices selected");
}

void App::handle_viewport_input() {
  ImGuiIO& io = ImGui::GetIO();
  const double mx = io.MousePos.x, my = io.MousePos.y;
  const double lx = mx - vp_x_, ly = my - vp_y_;
  const bool in_viewport = lx >= 0 && ly >= 0 && lx < vp_w_ && ly < vp_h_ && !io.WantCaptureMouse;
  const bool transfer_preview = transfer_.previewing();
  // In the side-by-side preview both halves share one camera: map the cursor into its half.
  const double cx = transfer_preview ? std::fmod(lx, vp_w_ / 2) : lx;

  hover_hit_.reset();
  if (in_viewport && !transfer_preview && picker_ && !navigating_) {
    const ui::Ray ray = camera_.ray_through(cx, ly);
    hover_hit_ = picker_->cast(ray.origin, ray.direction);
  }

  const double dx = mx - last_mouse_x_, dy = my - last_mouse_y_;
  last_mouse_x_ = mx;
  last_mouse_y_ = my;

  // Start of a gesture.
  for (int button = 0; button < 3; ++button) {
    if (!ImGui::IsMouseClicked(button) || !in_viewport || painting_ || navigating_) continue;
    const bool alt = io.KeyAlt;
    if (button == 0 && !alt && hover_hit_ && !transfer_preview) {
      painting_ = true;
      stroke_part_ = part_of_vertex(hover_hit_->vertex);
      session_->begin_stroke();
      paint_dab(cx, ly, true);
    } else {
      navigating_ = true;
      nav_button_ = button;
      nav_alt_ = alt;
    }
  }
  if (painting_) {
    if (ImGui::IsMouseDown(0)) {
      paint_dab(cx, ly, false);
    } else {
      painting_ = false;
      session_->end_stroke();
      report_stroke();
    }
  }
  if (navigating_) {
    if (!ImGui::IsMouseDown(nav_button_)) {
      navigating_ = false;
    } else if (dx != 0 || dy != 0) {
      if (nav_button_ == 0) camera_.orbit(dx, dy);
      else if (nav_button_ == 2 && nav_alt_) camera_.dolly(std::exp(-(dx + dy) * 0.005));
      else camera_.pan(dx, dy);  // MMB (with or without Alt), plain RMB drag
    }
  }
  if (in_viewport && io.MouseWheel != 0) {
    const double factor = std::pow(0.85, io.MouseWheel);
    if (hover_hit_) camera_.zoom_to(factor, hover_hit_->point);
    else camera_.dolly(factor);
  }
}

void App::paint_dab(double mx, double my, bool first) {
  const ImGuiIO& io = ImGui::GetIO();
  const BrushMode mode = ui::BrushController::mode_for(io.KeyCtrl, io.KeyShift);
  for (const Eigen::Vector2d& point : brush_.dab_points(mx, my, first)) {
    const ui::Ray ray = camera_.ray_through(point.x(), point.y());
    const auto hit = picker_ ? picker_->cast(ray.origin, ray.direction) : std::nullopt;
    if (!hit) continue;
    brush_.landed(point.x(), point.y());
    const BrushDab dab = brush_.dab(hit->point, camera_.world_per_pixel(camera_.project(hit->point).z()), mode);
    // The dab measures distances on the shape the user sees (no copy unless a partial weight blends).
    Positions scratch;
    const Positions& shape = shown_positions(scratch);
    apply_dab(session_->selection_for_stroke(), *session_->document().topology, shape, dab,
              brush_.mirror(session_->document().rest));
    session_->keep_selection_editable();
  }
}

void App::on_key(int key, int action, int mods) {
  ++input_events_;
  if (action == GLFW_PRESS || action == GLFW_REPEAT) key_presses_.emplace_back(key, mods);
}

bool App::key_tapped(int key) const {
  for (const auto& press : frame_keys_)
    if (press.first == key) return true;
  return false;
}

void App::handle_shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
  for (const auto& [key, mods] : frame_keys_) commands_.handle_key(key, mods);
}

void App::autosave_tick(bool force) {
  if (!options_.screenshot.empty() || offer_recovery_) return;
  const double t = now_s();
  const std::uint64_t state = session_->recovery_state_id();
  if (!force && !autosave_.due(t, state)) return;
  if (!session_->modified()) return;
  try {
    ui::write_autosave(recovery_path_, session_->document(), session_->selection(),
                            session_->active_sculpt(), session_->recovery_parts());
    autosave_.mark_written(t, state);
  } catch (const std::exception& e) {
    status(std::string("autosave failed: ") + e.what());
    autosave_.mark_written(t, state);  // retry at the next interval, not every frame
  }
}

void App::on_drop(const std::vector<std::string>& paths) {
  ++input_events_;
  if (paths.empty()) return;
  if (transfer_.take_drop(paths)) return;
  request({ui::PendingAction::open_file, paths[0]});
}

}  // namespace sk::gui
