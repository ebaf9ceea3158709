// Sculpt Transfer dialog and its side-by-side preview (source left, target right, linked cameras).
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "app/gui/app.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "core/tools/transfer/transfer.h"

namespace sk::gui {

namespace {

// The dialog's runner. The precompute (factoring K) depends only on the target document, which
// the dialog never changes in place (a new target is a new Document), so "Run again" with another
// method, mask or choice of sculpts reuses it. Runs never overlap (the dialog joins the previous
// run before starting one), so the cache needs no lock.
ui::TransferRunner transfer_runner() {
  struct Cache {
    std::shared_ptr<const Document> document;
    std::unique_ptr<TransferTarget> target;
  };
  auto cache = std::make_shared<Cache>();
  return [cache](const ui::TransferRequest& request, const ui::TransferProgress& progress) {
    if (!progress(0.0)) return std::vector<Positions>{};
    if (!cache->target || cache->document != request.target) {
      cache->target.reset();  // free the old factor before building the next one
      cache->document.reset();
      cache->target = std::make_unique<TransferTarget>(precompute_transfer_target(
          request.target->topology, request.target->rest,
          request.target->path.empty() ? "target" : request.target->path));
      cache->document = request.target;
    }
    std::vector<const Positions*> shapes;
    for (int i : request.sculpts)
      shapes.push_back(&request.source->sculpts[static_cast<std::size_t>(i)].positions);
    TransferOptions options;
    options.method = request.method;
    options.mask = request.mask;
    TransferResult result =
        transfer_sculpts(*cache->target, request.source->rest, shapes, options, progress);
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

void App::open_transfer_dialog() {
  transfer_ = std::make_unique<ui::TransferDialog>(load_sculpt_set, load_document,
                                                   transfer_runner());
  transfer_open_ = true;
  transfer_view_step_ = -1;
}

void App::draw_transfer_dialog() {
  using State = ui::TransferDialog::State;
  ui::TransferDialog& d = *transfer_;
  const bool preview = d.state() == State::preview;
  const ImGuiIO& io = ImGui::GetIO();
  if (preview) {
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 330, ImGui::GetFrameHeight() + 8), ImGuiCond_Always);
  } else {
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.45f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  }
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize;
  ImGui::SetNextWindowSizeConstraints(ImVec2(preview ? 320.f : 620.f, 0), ImVec2(preview ? 320.f : 620.f, 2000));
  if (!ImGui::Begin("Sculpt Transfer", &transfer_open_, flags)) {
    ImGui::End();
    return;
  }
  switch (d.state()) {
    case State::choosing: {
      ImGui::PushTextWrapPos(600);
      ImGui::TextWrapped("Source: glTF/GLB with morph targets, or an OBJ rest plus one OBJ per sculpt. "
                         "Target: a character with the same connectivity. Files can be dropped here.");
      ImGui::PopTextWrapPos();
      ImGui::SetNextItemWidth(480);
      ImGui::InputText("Source", &d.source_path);
      ImGui::SameLine();
      if (ImGui::Button("...##source")) { browse_for_ = BrowseFor::transfer_source; browser_popup_pending_ = true; }
      for (std::size_t k = 0; k < d.source_sculpt_objs.size(); ++k)
        ImGui::BulletText("sculpt OBJ: %s", d.source_sculpt_objs[k].c_str());
      if (ImGui::SmallButton("Add sculpt OBJ...")) { browse_for_ = BrowseFor::transfer_sculpt_obj; browser_popup_pending_ = true; }
      ImGui::SetNextItemWidth(480);
      ImGui::InputText("Target", &d.target_path);
      ImGui::SameLine();
      if (ImGui::Button("...##target")) { browse_for_ = BrowseFor::transfer_target; browser_popup_pending_ = true; }
      if (ImGui::Button("Use the open document as target")) {
        d.set_target_document(std::make_shared<Document>(session_->document()));
      }
      if (ImGui::Button("Load and check connectivity")) d.load();
      break;
    }
    case State::ready: {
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
      const bool target_is_open = d.target() && d.target()->num_vertices() == session_->num_vertices() &&
                                  d.target()->topology == session_->document().topology;
      ImGui::BeginDisabled(!target_is_open);
      if (ImGui::Checkbox("Mask with the painted selection", &d.use_mask) && d.use_mask)
        d.mask = session_->selection();
      ImGui::EndDisabled();
      if (ImGui::Button("Run")) d.run();
      ImGui::SameLine();
      if (ImGui::Button("Back")) d.back_to_choosing();
      break;
    }
    case State::running:
      ImGui::ProgressBar(static_cast<float>(d.progress()));
      if (ImGui::Button("Cancel")) d.cancel_run();
      break;
    case State::preview: {
      ImGui::Text("Sculpt %d / %zu: %s", d.step + 1, d.results().size(), d.results()[static_cast<std::size_t>(d.step)].name.c_str());
      if (ImGui::Button("< Prev") || key_tapped(GLFW_KEY_LEFT)) d.previous();
      ImGui::SameLine();
      if (ImGui::Button("Next >") || key_tapped(GLFW_KEY_RIGHT)) d.next();
      ImGui::Checkbox("Displacement heat map", &d.show_difference);
      ImGui::TextDisabled("left: source   right: transferred target");
      if (ImGui::Button("Accept")) {
        auto accepted = d.accept();
        if (accepted) {
          status("accepted " + std::to_string(accepted->second.size()) + " transferred sculpts");
          if (accepted->first.topology == session_->document().topology &&
              accepted->first.rest == session_->document().rest) {
            if (auto m = session_->add_sculpts(std::move(accepted->second), "Transfer sculpts"); !m.empty()) show_error(m);
            else autosave_tick(true);
          } else {
            accepted_transfer_ = std::move(accepted);
            request({ui::PendingAction::new_document, ""});
          }
        }
        transfer_open_ = false;
      }
      ImGui::SameLine();
      if (ImGui::Button("Run again")) d.run();
      ImGui::SameLine();
      if (ImGui::Button("Back")) d.back_to_choosing();
      break;
    }
    case State::done: transfer_open_ = false; break;
  }
  if (!d.message().empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", d.message().c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
  if (!transfer_open_) {
    transfer_->close();
    transfer_source_view_.reset();
    transfer_target_view_.reset();
    transfer_view_step_ = -1;
  }
}

void App::sync_transfer_preview() {
  ui::TransferDialog& d = *transfer_;
  if (!transfer_source_view_) {
    transfer_source_view_ = std::make_unique<GlMeshView>();
    transfer_target_view_ = std::make_unique<GlMeshView>();
    transfer_align_ = Eigen::umeyama(d.source()->rest.transpose(), d.target()->rest.transpose(), true);
    transfer_source_view_->set_mesh(*d.source()->topology, into_target_frame(d.source()->rest, transfer_align_));
    transfer_target_view_->set_mesh(*d.target()->topology, d.target()->rest);
    const Sphere t = bounds(d.target()->rest);
    camera_.width = vp_w_ / 2;
    camera_.height = vp_h_;
    camera_.frame(t.centre, t.radius);
    transfer_view_step_ = -1;
  }
  if (transfer_view_step_ == d.step && transfer_view_heat_ == d.show_difference) return;
  const Positions& source_shape = d.source()->sculpts[static_cast<std::size_t>(d.source_index_of_step())].positions;
  const Positions& target_shape = d.results()[static_cast<std::size_t>(d.step)].positions;
  transfer_source_view_->update_positions(into_target_frame(source_shape, transfer_align_));
  transfer_target_view_->update_positions(target_shape);
  if (d.show_difference) {
    // One scale for both sides, relative to each character's size, so the colours compare.
    const double rs = bounds(d.source()->rest).radius, rt = bounds(d.target()->rest).radius;
    Eigen::VectorXf hs = ((source_shape - d.source()->rest).rowwise().norm() / rs).cast<float>();
    Eigen::VectorXf ht = ((target_shape - d.target()->rest).rowwise().norm() / rt).cast<float>();
    const float peak = std::max({hs.size() ? hs.maxCoeff() : 0.f, ht.size() ? ht.maxCoeff() : 0.f, 1e-12f});
    transfer_source_view_->update_heat(hs / peak);
    transfer_target_view_->update_heat(ht / peak);
  }
  transfer_view_step_ = d.step;
  transfer_view_heat_ = d.show_difference;
}

void App::draw_transfer_viewports() {
  sync_transfer_preview();
  const FramebufferScale fb = framebuffer_scale();
  // Linked cameras: both halves use one camera; the source is drawn in the target's frame.
  render::DrawOptions options = draw_;
  options.show_selection = false;
  options.show_heat = transfer_->show_difference;
  const auto view = to_gl(camera_.view());
  const auto projection = to_gl(camera_.projection());
  for (int side = 0; side < 2; ++side) {
    const double half = vp_w_ / 2;
    place_viewport(fb, vp_x_ + side * half, half, side == 0 ? 2 : 0);
    (side == 0 ? transfer_source_view_ : transfer_target_view_)->renderer.draw(*programs_, view.data(), projection.data(), options);
    glDisable(GL_SCISSOR_TEST);
  }
  glViewport(0, 0, fb.width, fb.height);
}

}  // namespace sk::gui
