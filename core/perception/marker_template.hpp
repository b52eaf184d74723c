// Marker template of one rigid object: where its markers sit in its model
// frame. The labeller recognises the object by the distances between them.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"

namespace namo::perception {

struct MarkerTemplate {
  std::size_t count = 0;                                  // 3 .. kMaxMarkersPerObject
  Eigen::Vector3d p_model[limits::kMaxMarkersPerObject];  // [m], model frame

  MarkerTemplate() {
    for (Eigen::Vector3d& p : p_model) p.setZero();
  }
};

// kOk for a usable template: 3 to 8 finite markers, no two closer than
// minSeparation [m] (they would be indistinguishable), not all on one line.
[[nodiscard]] common::Status validateTemplate(const MarkerTemplate& tmpl, double minSeparation);

}  // namespace namo::perception
