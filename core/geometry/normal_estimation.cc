#include "core/geometry/normal_estimation.h"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_types.h>

#include "absl/strings/str_cat.h"

namespace fitgrasp {

absl::StatusOr<Eigen::Matrix3Xd> EstimateNormals(const PointCloud& cloud,
                                                 const NormalEstimationOptions& options) {
  if (cloud.size() < 3) {
    return absl::InvalidArgumentError(
        absl::StrCat("normal estimation needs at least 3 points, got ", cloud.size()));
  }
  if (options.radius <= 0.0 && options.k_neighbors < 3) {
    return absl::InvalidArgumentError(
        absl::StrCat("k_neighbors must be >= 3, got ", options.k_neighbors));
  }
  if (options.threads < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("normal estimation threads must be >= 1, got ", options.threads));
  }
  const Eigen::Vector3d viewpoint =
      options.viewpoint.value_or(cloud.sensor_origin.value_or(Eigen::Vector3d::Zero()));
  auto xyz = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  xyz->resize(static_cast<size_t>(cloud.size()));
  for (int i = 0; i < cloud.size(); ++i) {
    (*xyz)[static_cast<size_t>(i)].getVector3fMap() = cloud.points.col(i).cast<float>();
  }
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> estimator(
      static_cast<unsigned int>(options.threads));
  estimator.setInputCloud(xyz);
  if (options.radius > 0.0) {
    estimator.setRadiusSearch(options.radius);
  } else {
    estimator.setKSearch(options.k_neighbors);
  }
  const Eigen::Vector3f vp = viewpoint.cast<float>();
  estimator.setViewPoint(vp.x(), vp.y(), vp.z());
  pcl::PointCloud<pcl::Normal> normals;
  estimator.compute(normals);

  Eigen::Matrix3Xd out(3, cloud.size());
  for (int i = 0; i < cloud.size(); ++i) {
    Eigen::Vector3d n = normals[static_cast<size_t>(i)].getNormalVector3fMap().cast<double>();
    if (!n.allFinite() || n.squaredNorm() < 0.25) {
      n = viewpoint - cloud.points.col(i);
      if (n.squaredNorm() == 0.0) n = Eigen::Vector3d::UnitZ();
    }
    out.col(i) = n.normalized();
  }
  return out;
}

}  // namespace fitgrasp
