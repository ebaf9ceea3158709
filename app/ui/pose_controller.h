// The app's pose control: which pose the character is shown and edited in (an animation of the
// skinned glTF file at a time, or the bind pose), play/pause, the posed mesh the viewport shows and
// the tools edit (core/rig), and Apply of a fixed posed mesh as a rest-space corrective
// (core/tools/corrective) appended to the session's document as one undo entry. No window, no GL.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/ui/document_session.h"
#include "core/rig/pose.h"
#include "core/rig/skin.h"
#include "core/tools/corrective/corrective.h"

namespace sk::ui {

class PoseController {
 public:
  // A new document: reads its rig and animations and returns to the bind pose. A document without
  // a skin (or without animations) leaves the control unavailable, with the reason.
  void set_document(const Document& doc);
  bool available() const { return !animations_.empty(); }
  const std::string& unavailable_reason() const { return reason_; }
  const std::vector<AnimationInfo>& animations() const { return animations_; }

  // -1: the bind pose (the tools edit the active sculpt as in rest); else an index into animations().
  int animation() const { return animation_; }
  // Clamps to [-1, animations − 1]; the time goes to the animation's first key and play stops.
  void set_animation(int index);
  double time() const { return time_; }
  void set_time(double seconds);  // clamped to the animation's keys
  bool playing() const { return playing_; }
  void set_playing(bool on) { playing_ = on && posed(); }
  // Advances the time by `dt` seconds while playing, wrapping past the last key. True when it moved.
  bool tick(double dt);

  // True when an animation is chosen: the viewport shows positions() and Apply makes a corrective.
  bool posed() const { return animation_ >= 0; }
  PoseSpec spec() const;
  // The session's document at spec(), morph targets at their weights there except the session's
  // active sculpt, at its preview weight (as in rest, so an applied corrective shows), skinned;
  // computed again only when the pose, the shapes, the active sculpt or its weight changed.
  const Positions& positions(const DocumentSession& session);
  // Changes each time positions() computes a new mesh.
  std::uint64_t version() const { return version_; }

  // "corrective_<animation>_<time>", made unique among the session's sculpts.
  std::string default_name(const DocumentSession& session) const;
  // Stores `fixed` (the posed mesh edited, n×3) as corrective `name` at spec(): appended as the
  // last sculpt with its pose recorded, one undo entry. "" on success, else a message (no change;
  // also when the edit moved no vertex, as the CLI's --pose --as does).
  std::string apply(DocumentSession& session, const Positions& fixed, const std::string& name,
                    CorrectiveStats* stats = nullptr);

 private:
  Rig rig_;
  std::vector<AnimationInfo> animations_;
  std::string reason_;
  int animation_ = -1;
  double time_ = 0;
  bool playing_ = false;
  // positions() cache: the pose and session shape version it was computed for
  std::optional<Pose> pose_;
  std::uint64_t pose_shape_version_ = 0;
  int pose_active_ = -1;
  double pose_weight_ = 0;
  Positions positions_;
  std::uint64_t version_ = 0;
};

}  // namespace sk::ui
