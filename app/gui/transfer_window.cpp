#include "app/gui/transfer_window.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "app/gui/gl_matrix.h"
#include "core/io/io.h"
#include "core/tools/solver_cache.h"
#include "core/tools/transfer/transfer.h"

namespace sk::gui {

namespace {

// The dialog's runner. The precompute (factoring K) depends only on the target document, which
// the dialog never changes in place (a new target is a new Document), and on no transfer setting
// (solver_cache.h), so "Run again" with another method, mask or choice of sculpts reuses it. Runs
// never overlap (the dialog joins the previous run before starting one), so the cache needs no
// lock. It holds the document so that its address stays a valid key.
ui::TransferRunner transfer_runner() {
  struct Cache {
    std::shared_ptr<const Document> document;
    SolverCache<TransferTarget> target{{}};  // K depends on no transfer setting
  };
  auto cache = std::make_shared<Cache>();
  return [cache](const ui::TransferRequest& request, const ui::TransferProgress& progress) {
    if (!progress(0.0)) return std::vector<Positions>{};
    TransferOptions options;
    options.method = request.method;
    options.mask = request.mask;
    const TransferTarget& target = cache->target.get(request.target.get(), {}, [&] {
      return std::make_unique<TransferTarget>(precompute_transfer_target(
          request.target->topology, request.target->rest,
          request.target->path.empty() ? "target" : request.target->path));
    });
    cache->document = request.target;
    std::vector<Positions> chosen;
    for (int i : request.sculpts) chosen.push_back(request.source->sculpt_positions(i));
    std::vector<const Positions*> shapes;
    for (const Positions& shape : chosen) shapes.push_back(&shape);
    TransferResult result = transfer_sculpts(target, request.source->rest, shapes, options, progress);
    if (result.cancelled) return std::vector<Positions>{};
    return std::move(result.sculpts);
  };
}

struct Sphere {
  Eigen::Vector3d centre;
  double radius;
};
Sphere bounds(const Positions& p) {
  const Eigen::Vector3d lo = p.colwise().minCoeff().transpose(), hi = p.colwise().maxCoeff().transpose();
  return {0.5 * (lo + hi), std::max(0.5 * (hi - lo).norm(), 1e-6)};
}

// The source characters' shapes moved into the target's frame (similarity fit of the two rest
// shapes, which share connectivity), so one camera shows both from the same side.
Positions into_target_frame(const Positions& p, const Eigen::Matrix4d& align) {
  Positions out(p.rows(), 3);
  const Eigen::Matrix3d a = align.topLeftCorner<3, 3>();
  const Eigen::RowVector3d t = align.topRightCorner<3, 1>().transpose();
  out = p * a.transpose();
  out.rowwise() += t;
  return out;
}

}  // namespace

void TransferWindow::open() {
  dialog_ = std::make_unique<ui::TransferDialog>(load_sculpt_set, load_document, transfer_runner());
  open_ = true;
  view_step_ = -1;
}

bool TransferWindow::previewing() const {
  return open_ && dialog_ && dialog_->state() == ui::TransferDialog::State::preview;
}

bool TransferWindow::running() const {
  return dialog_ && dialog_->state() == ui::TransferDialog::State::running;
}

std::optional<std::string> TransferWindow::poll() {
  using State = ui::TransferDialog::State;
  if (!dialog_) return std::nullopt;
  const State before = dialog_->state();
  dialog_->poll();
  if (before != State::running) return std::nullopt;
  if (dialog_->state() == State::preview)
    return "transfer preview: " + std::to_string(dialog_->results().size()) + " sculpts";
  if (dialog_->state() == State::ready) return dialog_->message();
  return std::nullopt;
}

bool TransferWindow::take_drop(const std::vector<std::string>& paths) {
  if (!open_ || !dialog_ || dialog_->state() != ui::TransferDialog::State::choosing || paths.empty())
    return false;
  dialog_->source_path = paths[0];
  if (paths.size() > 1) dialog_->target_path = paths[1];
  return true;
}

void TransferWindow::set_file(const FileChoice& choice) {
  if (!dialog_) return;
  switch (choice.purpose) {
    case FilePurpose::transfer_source: dialog_->source_path = choice.path; break;
    case FilePurpose::transfer_target: dialog_->target_path = choice.path; break;
    case FilePurpose::transfer_sculpt_obj: dialog_->source_sculpt_objs.push_back(choice.path); break;
    case FilePurpose::open:
    case FilePurpose::save_as: break;
  }
}

void TransferWindow::draw_choosing(const ui::DocumentSession& session, Events& events) {
  ui::TransferDialog& d = *dialog_;
  ImGui::PushTextWrapPos(600);
  ImGui::TextWrapped("Source: glTF/GLB with morph targets, or an OBJ rest plus one OBJ per sculpt. "
                     "Target: a character with the same connectivity. Files can be dropped here.");
  ImGui::PopTextWrapPos();
  ImGui::SetNextItemWidth(480);
  ImGui::InputText("Source", &d.source_path);
  ImGui::SameLine();
  if (ImGui::Button("...##source")) events.browse = FilePurpose::transfer_source;
  for (const std::string& obj : d.source_sculpt_objs) ImGui::BulletText("sculpt OBJ: %s", obj.c_str());
  if (ImGui::SmallButton("Add sculpt OBJ...")) events.browse = FilePurpose::transfer_sculpt_obj;
  ImGui::SetNextItemWidth(480);
  ImGui::InputText("Target", &d.target_path);
  ImGui::SameLine();
  if (ImGui::Button("...##target")) events.browse = FilePurpose::transfer_target;
  if (ImGui::Button("Use the open document as target"))
    d.set_target_document(std::make_shared<Document>(session.document()));
  if (ImGui::Button("Load and check connectivity")) d.load();
}

void TransferWindow::draw_ready(const ui::DocumentSession& session) {
  ui::TransferDialog& d = *dialog_;
  ImGui::Text("Source %s: %zu sculpts, %d vertices", d.source_path.c_str(), d.source()->sculpts.size(),
              d.source()->num_vertices());
  ImGui::TextColored(ImVec4(0.5f, 0.9f, 0.5f, 1), "Connectivity matches the target.");
  ImGui::BeginChild("sculpts", ImVec2(0, 150), true);
  for (std::size_t k = 0; k < d.chosen.size(); ++k) {
    bool on = d.chosen[k];
    if (ImGui::Checkbox(d.source()->sculpts[k].name.c_str(), &on)) d.chosen[k] = on;
  }
  ImGui::EndChild();
  if (ImGui::SmallButton("All")) d.chosen.assign(d.chosen.size(), true);
  ImGui::SameLine();
  if (ImGui::SmallButton("None")) d.chosen.assign(d.chosen.size(), false);
  int method = d.method == TransferMethod::pixar ? 0 : 1;
  if (ImGui::Combo("Method", &method, "pixar (rotation-aware)\0sp04 (deformation transfer)\0"))
    d.method = method == 0 ? TransferMethod::pixar : TransferMethod::sp04;
  const bool target_is_open = d.target() && d.target()->num_vertices() == session.num_vertices() &&
                              d.target()->topology == session.document().topology;
  ImGui::BeginDisabled(!target_is_open);
  if (ImGui::Checkbox("Mask with the painted selection", &d.use_mask) && d.use_mask) d.mask = session.selection();
  ImGui::EndDisabled();
  if (ImGui::Button("Run")) d.run();
  ImGui::SameLine();
  if (ImGui::Button("Back")) d.back_to_choosing();
}

void TransferWindow::draw_preview(const KeyTapped& tapped, Events& events) {
  ui::TransferDialog& d = *dialog_;
  ImGui::Text("Sculpt %d / %zu: %s", d.step + 1, d.results().size(),
              d.results()[static_cast<std::size_t>(d.step)].name.c_str());
  if (ImGui::Button("< Prev") || tapped(GLFW_KEY_LEFT)) d.previous();
  ImGui::SameLine();
  if (ImGui::Button("Next >") || tapped(GLFW_KEY_RIGHT)) d.next();
  ImGui::Checkbox("Displacement heat map", &d.show_difference);
  ImGui::TextDisabled("left: source   right: transferred target");
  if (ImGui::Button("Accept")) {
    events.accepted = d.accept();
    open_ = false;
  }
  ImGui::SameLine();
  if (ImGui::Button("Run again")) d.run();
  ImGui::SameLine();
  if (ImGui::Button("Back")) d.back_to_choosing();
}

TransferWindow::Events TransferWindow::draw(const ui::DocumentSession& session, const KeyTapped& tapped) {
  using State = ui::TransferDialog::State;
  Events events;
  if (!open_ || !dialog_) return events;
  ui::TransferDialog& d = *dialog_;
  const bool preview = d.state() == State::preview;
  const ImGuiIO& io = ImGui::GetIO();
  if (preview)
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 330, ImGui::GetFrameHeight() + 8), ImGuiCond_Always);
  else
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.45f), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize;
  const float width = preview ? 320.f : 620.f;
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, 2000));
  if (!ImGui::Begin("Sculpt Transfer", &open_, flags)) {
    ImGui::End();
    return events;
  }
  switch (d.state()) {
    case State::choosing: draw_choosing(session, events); break;
    case State::ready: draw_ready(session); break;
    case State::running:
      ImGui::ProgressBar(static_cast<float>(d.progress()));
      if (ImGui::Button("Cancel")) d.cancel_run();
      break;
    case State::preview: draw_preview(tapped, events); break;
    case State::done: open_ = false; break;
  }
  if (!d.message().empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", d.message().c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
  if (!open_) {
    d.close();
    drop_preview();
  }
  return events;
}

void TransferWindow::drop_preview() {
  source_view_.reset();
  target_view_.reset();
  view_step_ = -1;
}

void TransferWindow::sync_preview(ui::OrbitCamera& camera, double half_width, double height) {
  ui::TransferDialog& d = *dialog_;
  if (!source_view_) {
    source_view_ = std::make_unique<GlMeshView>();
    target_view_ = std::make_unique<GlMeshView>();
    align_ = Eigen::umeyama(d.source()->rest.transpose(), d.target()->rest.transpose(), true);
    source_view_->set_mesh(*d.source()->topology, into_target_frame(d.source()->rest, align_));
    target_view_->set_mesh(*d.target()->topology, d.target()->rest);
    const Sphere t = bounds(d.target()->rest);
    camera.width = half_width;
    camera.height = height;
    camera.frame(t.centre, t.radius);
    view_step_ = -1;
  }
  if (view_step_ == d.step && view_heat_ == d.show_difference) return;
  const Positions source_shape = d.source()->sculpt_positions(d.source_index_of_step());
  const Positions target_shape = d.results()[static_cast<std::size_t>(d.step)].shape.positions(d.target()->rest);
  source_view_->update_positions(into_target_frame(source_shape, align_));
  target_view_->update_positions(target_shape);
  if (d.show_difference) {
    // One scale for both sides, relative to each character's size, so the colours compare.
    const double rs = bounds(d.source()->rest).radius, rt = bounds(d.target()->rest).radius;
    Eigen::VectorXf hs = ((source_shape - d.source()->rest).rowwise().norm() / rs).cast<float>();
    Eigen::VectorXf ht = ((target_shape - d.target()->rest).rowwise().norm() / rt).cast<float>();
    const float peak = std::max({hs.size() ? hs.maxCoeff() : 0.f, ht.size() ? ht.maxCoeff() : 0.f, 1e-12f});
    source_view_->update_heat(hs / peak);
    target_view_->update_heat(ht / peak);
  }
  view_step_ = d.step;
  view_heat_ = d.show_difference;
}

void TransferWindow::render(const render::MeshPrograms& programs, ui::OrbitCamera& camera, double half_width,
                            double height, render::DrawOptions draw, const std::function<void(int side)>& place) {
  sync_preview(camera, half_width, height);
  // Linked cameras: both halves use one camera; the source is drawn in the target's frame.
  draw.show_selection = false;
  draw.show_heat = dialog_->show_difference;
  const auto view = to_gl(camera.view());
  const auto projection = to_gl(camera.projection());
  for (int side = 0; side < 2; ++side) {
    place(side);
    (side == 0 ? source_view_ : target_view_)->renderer.draw(programs, view.data(), projection.data(), draw);
  }
}

void TransferWindow::release() {
  dialog_.reset();
  drop_preview();
  open_ = false;
}

}  // namespace sk::gui
