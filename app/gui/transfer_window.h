// The Sculpt Transfer window: the headless TransferDialog, its ImGui panel and its side-by-side
// preview (source left in the target's frame, transferred target right, one linked camera).
#pragma once
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/gui/file_popup.h"
#include "app/gui/gl_mesh_view.h"
#include "app/ui/camera.h"
#include "app/ui/document_session.h"
#include "app/ui/transfer_dialog.h"

namespace sk::gui {

class TransferWindow {
 public:
  using Accepted = std::pair<Document, std::vector<Sculpt>>;
  // What the panel asks the app to do this frame.
  struct Events {
    std::optional<FilePurpose> browse;  // open the file popup for this field
    std::optional<Accepted> accepted;   // the user accepted these sculpts (the window closed)
  };

  void open();  // a fresh dialog
  bool is_open() const { return open_; }
  // The dialog shows its results: the viewport draws the side-by-side pair.
  bool previewing() const;
  bool running() const;  // a transfer is computing (the app keeps drawing frames)
  // Call every frame: advances a running transfer; a status line when a run finished.
  std::optional<std::string> poll();
  // Files dropped on the window while choosing: the first is the source, a second the target.
  bool take_drop(const std::vector<std::string>& paths);
  // A file the popup chose for one of the dialog's fields.
  void set_file(const FileChoice& choice);
  // The panel. `session` is the open document (as target, for the selection mask).
  Events draw(const ui::DocumentSession& session, const KeyTapped& tapped);
  // The side-by-side preview; `place(side)` sets up the viewport half (0 = left).
  void render(const render::MeshPrograms& programs, ui::OrbitCamera& camera, double half_width,
              double height, render::DrawOptions draw, const std::function<void(int side)>& place);
  // Frees the dialog and the GL meshes (while the GL context still exists).
  void release();

 private:
  void draw_choosing(const ui::DocumentSession& session, Events& events);
  void draw_ready(const ui::DocumentSession& session);
  void draw_preview(const KeyTapped& tapped, Events& events);
  void sync_preview(ui::OrbitCamera& camera, double half_width, double height);
  void drop_preview();

  std::unique_ptr<ui::TransferDialog> dialog_;
  bool open_ = false;
  std::unique_ptr<GlMeshView> source_view_, target_view_;
  int view_step_ = -1;
  bool view_heat_ = false;
  Eigen::Matrix4d align_ = Eigen::Matrix4d::Identity();
};

}  // namespace sk::gui
