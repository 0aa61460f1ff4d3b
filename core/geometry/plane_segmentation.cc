#include "core/geometry/plane_segmentation.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace fitgrasp {

std::optional<PlaneFit> FindDominantPlane(const Eigen::Matrix3Xd& points,
                                          const PlaneSegmentationOptions& options) {
  if (points.cols() < 3) return std::nullopt;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(static_cast<size_t>(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    (*cloud)[static_cast<size_t>(i)].getVector3fMap() = points.col(i).cast<float>();
  }
  pcl::SACSegmentation<pcl::PointXYZ> seg(/*random=*/false);
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(options.distance);
  seg.setMaxIterations(options.max_iterations);
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  if (coefficients.values.size() != 4 ||
      static_cast<double>(inliers.indices.size()) <
          options.min_inlier_fraction * static_cast<double>(points.cols())) {
    return std::nullopt;
  }
  PlaneFit fit;
  const Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  const double norm = n.norm();
  if (!(norm > 0.0)) return std::nullopt;
  fit.normal = n / norm;
  fit.offset = coefficients.values[3] / norm;
  fit.inliers.assign(inliers.indices.begin(), inliers.indices.end());
  return fit;
}

}  // namespace fitgrasp
