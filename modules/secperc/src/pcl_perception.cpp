// PCL kernels: RANSAC plane, supervoxels + LCCP, k-d tree queries, normals (see pcl_backend.hpp).
#include "pcl_backend.hpp"
#include <pcl/features/normal_3d.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>
#include <numeric>

namespace cv {
namespace secperc {
namespace detail {

namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr toXyz(const std::vector<cv::Vec3f>& points) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    cloud->resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) (*cloud)[i] = pcl::PointXYZ(points[i][0], points[i][1], points[i][2]);
    return cloud;
}

/** Union-find over supervoxel labels. */
struct Components {
    std::map<uint32_t, uint32_t> parent;
    uint32_t find(uint32_t a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    }
    void join(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

cv::Vec2f chroma(const pcl::PointXYZRGBA& c) {
    float sum = float(c.r) + float(c.g) + float(c.b) + 1e-3f;
    return cv::Vec2f(c.r / sum, c.g / sum);
}

}  // namespace

cv::Vec4d ransacPlane(const std::vector<cv::Vec3f>& points, double threshold, int iterations, int& inliers) {
    pcl::SACSegmentation<pcl::PointXYZ> sac;
    sac.setOptimizeCoefficients(true);
    sac.setModelType(pcl::SACMODEL_PLANE);
    sac.setMethodType(pcl::SAC_RANSAC);
    sac.setDistanceThreshold(threshold);
    sac.setMaxIterations(iterations);
    sac.setInputCloud(toXyz(points));
    pcl::PointIndices indices;
    pcl::ModelCoefficients model;
    sac.segment(indices, model);
    inliers = (int)indices.indices.size();
    if (model.values.size() != 4) return cv::Vec4d(0, 0, 0, 0);
    cv::Vec4d c(model.values[0], model.values[1], model.values[2], model.values[3]);
    double n = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    c *= (c[3] < 0 ? -1.0 : 1.0) / n;  // the origin (camera) on the positive side: d > 0
    return c;
}

std::vector<int> lccpLabels(const std::vector<cv::Vec3f>& points, const std::vector<cv::Vec3b>& colours,
                            const SegmentationParams& p) {
    typedef pcl::PointXYZRGBA PointT;
    pcl::PointCloud<PointT>::Ptr cloud(new pcl::PointCloud<PointT>);
    cloud->resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        PointT& q = (*cloud)[i];
        q.x = points[i][0];
        q.y = points[i][1];
        q.z = points[i][2];
        q.b = colours[i][0];
        q.g = colours[i][1];
        q.r = colours[i][2];
        q.a = 255;
    }
    pcl::SupervoxelClustering<PointT> super(p.voxelResolution, p.seedResolution);
    super.setUseSingleCameraTransform(false);  // metric voxels (DESIGN field notes)
    super.setInputCloud(cloud);
    super.setColorImportance(p.colourImportance);
    super.setSpatialImportance(p.spatialImportance);
    super.setNormalImportance(p.normalImportance);
    std::map<uint32_t, pcl::Supervoxel<PointT>::Ptr> clusters;
    super.extract(clusters);
    std::vector<int> labels(points.size(), 0);
    if (clusters.empty()) return labels;
    std::multimap<uint32_t, uint32_t> adjacency;
    super.getSupervoxelAdjacency(adjacency);

    pcl::LCCPSegmentation<PointT> lccp;
    lccp.setConcavityToleranceThreshold(p.concavityToleranceDeg);
    lccp.setSanityCheck(p.sanityCheck);
    lccp.setSmoothnessCheck(true, p.voxelResolution, p.seedResolution, p.smoothnessThreshold);
    lccp.setKFactor(p.kFactor);
    lccp.setInputSupervoxels(clusters, adjacency);
    lccp.setMinSegmentSize(p.minSupervoxelSize);
    lccp.segment();
    std::map<uint32_t, uint32_t> segmentOf;
    lccp.getSupervoxelToSegmentMap(segmentOf);

    // split LCCP segments where neighbouring supervoxels differ in chromaticity (coplanar touching objects)
    Components comp;
    for (const auto& c : clusters) comp.parent[c.first] = c.first;
    for (const auto& edge : adjacency) {
        if (edge.first >= edge.second || segmentOf[edge.first] != segmentOf[edge.second]) continue;
        bool similar = p.chromaSplit <= 0 || cv::norm(chroma(clusters[edge.first]->centroid_) -
                                                      chroma(clusters[edge.second]->centroid_)) <= p.chromaSplit;
        if (similar) comp.join(edge.first, edge.second);
    }
    pcl::PointCloud<pcl::PointXYZL>::Ptr svLabels = super.getLabeledCloud();
    for (size_t i = 0; i < svLabels->size() && i < labels.size(); ++i) {
        uint32_t sv = (*svLabels)[i].label;
        labels[i] = (sv == 0 || !comp.parent.count(sv)) ? 0 : (int)comp.find(sv);
    }
    return labels;
}

struct NearestNeighbours::Impl {
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
};

NearestNeighbours::NearestNeighbours(const std::vector<cv::Vec3f>& points) : impl_(new Impl) {
    CV_Assert(!points.empty());
    impl_->tree.setInputCloud(toXyz(points));
}

NearestNeighbours::~NearestNeighbours() = default;

double NearestNeighbours::nearest(const cv::Vec3f& q, int* index) const {
    std::vector<int> idx(1);
    std::vector<float> d2(1);
    impl_->tree.nearestKSearch(pcl::PointXYZ(q[0], q[1], q[2]), 1, idx, d2);
    if (index) *index = idx[0];
    return std::sqrt((double)d2[0]);
}

std::vector<int> NearestNeighbours::knn(const cv::Vec3f& q, int k) const {
    std::vector<int> idx(k);
    std::vector<float> d2(k);
    int found = impl_->tree.nearestKSearch(pcl::PointXYZ(q[0], q[1], q[2]), k, idx, d2);
    idx.resize(std::max(found, 0));
    return idx;
}

std::vector<cv::Vec3f> estimateNormals(const std::vector<cv::Vec3f>& points, int k, const cv::Vec3f& viewpoint) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(toXyz(points));
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    ne.setSearchMethod(tree);
    ne.setKSearch(std::min<int>(k, (int)points.size()));
    ne.setViewPoint(viewpoint[0], viewpoint[1], viewpoint[2]);
    pcl::PointCloud<pcl::Normal> normals;
    ne.compute(normals);
    std::vector<cv::Vec3f> out(points.size(), cv::Vec3f(0, 0, 0));
    for (size_t i = 0; i < normals.size() && i < out.size(); ++i)
        if (std::isfinite(normals[i].normal_x))
            out[i] = cv::Vec3f(normals[i].normal_x, normals[i].normal_y, normals[i].normal_z);
    return out;
}

}  // namespace detail
}  // namespace secperc
}  // namespace cv
