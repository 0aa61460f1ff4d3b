#include "core/geometry/cloud_io.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"

namespace fitgrasp {
namespace {

bool HasField(const pcl::PCLPointCloud2& blob, const std::string& name) {
  for (const auto& f : blob.fields) {
    if (f.name == name) return true;
  }
  return false;
}

}  // namespace

absl::StatusOr<PointCloud> LoadPointCloud(const std::string& path,
                                          const CloudLoadOptions& options) {
  if (!(options.unit_scale > 0.0) || !std::isfinite(options.unit_scale)) {
    return absl::InvalidArgumentError(
        absl::StrCat("unit_scale must be a positive number, got ", options.unit_scale));
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return absl::NotFoundError(absl::StrCat("point cloud file not found: '", path, "'"));
  }
  const std::string ext = absl::AsciiStrToLower(std::filesystem::path(path).extension().string());
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int rc = -1;
  if (ext == ".pcd") {
    pcl::PCDReader reader;
    int pcd_version = 0;
    // PCL 1.13's read() crashes on a header without FIELDS (any text file) and parses the header
    // itself as ASCII data when there is no DATA line (data offset 0): check the header first.
    int data_type = -1;
    unsigned int data_offset = 0;
    rc = reader.readHeader(path, blob, origin, orientation, pcd_version, data_type, data_offset);
    if (rc >= 0 && (data_offset == 0 || blob.fields.empty())) rc = -1;
    if (rc >= 0) rc = reader.read(path, blob, origin, orientation, pcd_version);
  } else if (ext == ".ply") {
    pcl::PLYReader reader;
    int ply_version = 0;
    rc = reader.read(path, blob, origin, orientation, ply_version);
  } else {
    return absl::InvalidArgumentError(absl::StrCat("unsupported point cloud extension '", ext,
                                                   "' for '", path, "' (use .pcd or .ply)"));
  }
  if (rc < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("could not parse point cloud '", path, "' (PCL reader code ", rc, ")"));
  }
  if (!HasField(blob, "x") || !HasField(blob, "y") || !HasField(blob, "z")) {
    return absl::InvalidArgumentError(absl::StrCat("point cloud '", path, "' has no x/y/z fields"));
  }
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2(blob, xyz);
  PointCloud cloud;
  const int n = static_cast<int>(xyz.size());
  cloud.points.resize(3, n);
  for (int i = 0; i < n; ++i) {
    cloud.points.col(i) = xyz[i].getVector3fMap().cast<double>() * options.unit_scale;
  }
  if (HasField(blob, "normal_x") && HasField(blob, "normal_y") && HasField(blob, "normal_z")) {
    pcl::PointCloud<pcl::Normal> normals;
    pcl::fromPCLPointCloud2(blob, normals);
    cloud.normals.resize(3, n);
    for (int i = 0; i < n; ++i) {
      cloud.normals.col(i) = normals[i].getNormalVector3fMap().cast<double>();
    }
  }
  if (HasField(blob, "label")) {
    pcl::PointCloud<pcl::Label> labels;
    pcl::fromPCLPointCloud2(blob, labels);
    cloud.labels.resize(n);
    for (int i = 0; i < n; ++i) cloud.labels[i] = static_cast<int32_t>(labels[i].label);
  }
  if (!origin.head<3>().isZero()) {
    cloud.sensor_origin = origin.head<3>().cast<double>() * options.unit_scale;
  }
  cloud.width = static_cast<int>(blob.width);
  cloud.height = static_cast<int>(blob.height);
  cloud.frame_id = "camera";

  int dropped = 0;
  PointCloud finite = RemoveNonFinite(cloud, &dropped);
  if (dropped > 0 && !options.drop_non_finite) {
    return absl::InvalidArgumentError(
        absl::StrCat("point cloud '", path, "' has ", dropped, " non-finite points"));
  }
  if (finite.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("point cloud '", path, "' has no finite point (", n, " points read)"));
  }
  if (dropped == 0) {
    finite.width = cloud.width;
    finite.height = cloud.height;
  }
  return finite;
}

absl::Status SavePointCloudPcd(const std::string& path, const PointCloud& cloud) {
  if (path.empty()) return absl::InvalidArgumentError("empty output path for PCD file");
  const int n = cloud.size();
  pcl::PCLPointCloud2 blob;
  pcl::PointCloud<pcl::PointXYZ> xyz;
  xyz.resize(n);
  for (int i = 0; i < n; ++i) xyz[i].getVector3fMap() = cloud.points.col(i).cast<float>();
  pcl::toPCLPointCloud2(xyz, blob);
  if (cloud.has_normals()) {
    pcl::PointCloud<pcl::Normal> normals;
    normals.resize(n);
    for (int i = 0; i < n; ++i) {
      normals[i].getNormalVector3fMap() = cloud.normals.col(i).cast<float>();
      normals[i].curvature = 0.0f;
    }
    pcl::PCLPointCloud2 nblob, merged;
    pcl::toPCLPointCloud2(normals, nblob);
    pcl::concatenateFields(blob, nblob, merged);
    blob = merged;
  }
  if (cloud.has_labels()) {
    pcl::PointCloud<pcl::Label> labels;
    labels.resize(n);
    for (int i = 0; i < n; ++i) labels[i].label = static_cast<uint32_t>(cloud.labels[i]);
    pcl::PCLPointCloud2 lblob, merged;
    pcl::toPCLPointCloud2(labels, lblob);
    pcl::concatenateFields(blob, lblob, merged);
    blob = merged;
  }
  if (cloud.width > 0 && cloud.height > 0 && cloud.width * cloud.height == n) {
    blob.width = static_cast<uint32_t>(cloud.width);
    blob.height = static_cast<uint32_t>(cloud.height);
  }
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  if (cloud.sensor_origin) origin.head<3>() = cloud.sensor_origin->cast<float>();
  pcl::PCDWriter writer;
  if (writer.writeBinaryCompressed(path, blob, origin, Eigen::Quaternionf::Identity()) != 0) {
    return absl::InternalError(absl::StrCat("could not write PCD file '", path, "'"));
  }
  return absl::OkStatus();
}

}  // namespace fitgrasp
