#include "app/ui/pose_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/error.h"

namespace sk::ui {

void PoseController::set_document(const Document& doc) {
  *this = PoseController();
  try {
    rig_ = read_rig(doc);
    animations_ = document_animations(doc);
    if (animations_.empty()) reason_ = "the character has no animation";
  } catch (const Error& e) {
    reason_ = e.problem();
  }
}

void PoseController::set_animation(int index) {
  animation_ = std::clamp(index, -1, static_cast<int>(animations_.size()) - 1);
  time_ = posed() ? animations_[animation_].first : 0;
  playing_ = false;
}

void PoseController::set_time(double seconds) {
  if (!posed()) return;
  const AnimationInfo& a = animations_[animation_];
  time_ = std::clamp(seconds, a.first, a.last);
}

bool PoseController::tick(double dt) {
  if (!playing_ || !posed() || dt <= 0) return false;
  const AnimationInfo& a = animations_[animation_];
  const double span = a.last - a.first;
  time_ = span > 0 ? a.first + std::fmod(time_ - a.first + dt, span) : a.first;
  return span > 0;
}

PoseSpec PoseController::spec() const {
  return posed() ? PoseSpec{animations_[animation_].name, time_} : PoseSpec{};
}

const Positions& PoseController::positions(const DocumentSession& session) {
  const PoseSpec now = spec();
  const bool same = pose_ && pose_->spec.animation == now.animation && pose_->spec.time == now.time &&
                    pose_shape_version_ == session.shape_version() && pose_active_ == session.active_sculpt() &&
                    pose_weight_ == session.preview_weight();
  if (!same) {
    const Document& doc = session.document();
    pose_ = evaluate_pose(doc, rig_, now);
    pose_active_ = session.active_sculpt();
    pose_weight_ = session.preview_weight();
    if (pose_active_ >= 0) set_shape_weight(doc, *pose_, doc.sculpts[pose_active_].name, pose_weight_);
    positions_ = posed_positions(doc, rig_, *pose_);
    pose_shape_version_ = session.shape_version();
    ++version_;
  }
  return positions_;
}

std::string PoseController::default_name(const DocumentSession& session) const {
  if (!posed()) return session.unique_name("corrective_bind");
  char t[32];
  std::snprintf(t, sizeof t, "%.2f", time_);
  std::string time = t;
  time.erase(time.find_last_not_of('0') + 1);
  if (time.back() == '.') time.pop_back();
  return session.unique_name("corrective_" + animations_[animation_].name + "_" + time);
}

std::string PoseController::apply(DocumentSession& session, const Positions& fixed, const std::string& name,
                                  CorrectiveStats* stats) {
  if (!posed()) return "choose an animation first: a corrective is made in a pose";
  if (name.empty()) return "a corrective needs a name";
  if (fixed.rows() != session.num_vertices()) return "the fixed mesh does not match the document";
  positions(session);  // the pose the fix was made on, for the document as it is now
  try {
    CorrectiveStats own_stats;
    CorrectiveStats& counted = stats ? *stats : own_stats;
    const Positions sculpt = corrective_sculpt(session.document(), rig_, *pose_, fixed, {}, &counted);
    if (counted.moved == 0) return "the edit moved no vertex, so no corrective is added";
    return session.add_corrective(name, sculpt, rig_, *pose_);
  } catch (const Error& e) {
    return e.what();
  }
}

}  // namespace sk::ui
