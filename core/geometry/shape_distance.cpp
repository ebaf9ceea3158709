#include "core/geometry/shape_distance.h"

#include <stdexcept>

#include "core/base/enum_names.h"
#include "core/base/error.h"
#include "core/numerics/rotation.h"

namespace sk {

constexpr EnumName<ShapeAlignment> kAlignments[] = {{ShapeAlignment::none, "none"},
                                                     {ShapeAlignment::translation, "translation"},
                                                     {ShapeAlignment::rigid, "rigid"}};

ShapeAlignment parse_shape_alignment(const std::string& name, const std::string& where) {
  return parse_enum<ShapeAlignment>(name, kAlignments, "alignment", where);
}

ShapeDistance measure_shape_distance(const Positions& a, const Positions& b,
                                     ShapeAlignment alignment) {
  if (a.rows() != b.rows())
    throw std::invalid_argument("measure_shape_distance: vertex counts differ");
  ShapeDistance d;
  d.diagonal = bounding_box_diagonal(b);
  if (a.rows() == 0) return d;
  Positions aligned = a;
  if (alignment != ShapeAlignment::none) {
    const Eigen::RowVector3d mean_a = a.colwise().mean(), mean_b = b.colwise().mean();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    if (alignment == ShapeAlignment::rigid)
      R = closest_rotation((b.rowwise() - mean_b).transpose() * (a.rowwise() - mean_a));
    aligned = ((a.rowwise() - mean_a) * R.transpose()).rowwise() + mean_b;
  }
  const Eigen::VectorXd distance = (aligned - b).rowwise().norm();
  d.rms = std::sqrt(distance.squaredNorm() / double(distance.size()));
  d.max = distance.maxCoeff(&d.max_vertex);
  return d;
}

}  // namespace sk
