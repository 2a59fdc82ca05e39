// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef OPENCV_OMNIVIO_POINT_CLOUD_HPP
#define OPENCV_OMNIVIO_POINT_CLOUD_HPP

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnivio {

//! @addtogroup omnivio
//! @{

/** @brief Largest PointCloudBuffer capacity (and OmniVoOptions::maxCloudPoints): 2^24 points, 192 MiB,
allocated by the constructor (issue #17: a larger capacity is refused, not allocated). */
static const int kMaxCloudPoints = 1 << 24;

/** @brief Fixed-capacity point cloud: once full, each new point replaces the oldest, so a long run keeps its
memory flat. Storage is allocated once by the constructor. */
class CV_EXPORTS PointCloudBuffer {
public:
    /** @brief capacity in [1, kMaxCloudPoints] (StsBadArg naming the limit otherwise). */
    explicit PointCloudBuffer(int capacity = 200000);

    /** @brief Adds a point (non-finite points are ignored and counted by rejected()). */
    void add(const Point3f& p);
    /** @brief Removes all points (capacity kept). */
    void clear();
    /** @brief Number of points held (<= capacity). */
    int size() const { return count_; }
    int capacity() const { return (int)points_.size(); }
    /** @brief Points added in total, including the replaced ones. */
    int64 added() const { return added_; }
    int64 rejected() const { return rejected_; }
    /** @brief The points, oldest first. */
    std::vector<Point3f> points() const;

    /** @brief Writes binary little-endian PLY ("format binary_little_endian 1.0", float x y z). Throws StsError
    naming the path if the file cannot be written. */
    void writePly(const std::string& path) const;

private:
    std::vector<Point3f> points_;
    int next_ = 0, count_ = 0;
    int64 added_ = 0, rejected_ = 0;
};

/** @brief Reads a PLY file written by PointCloudBuffer::writePly or any PLY with float x, y, z as the first
vertex properties (ascii or binary_little_endian). Throws StsParseError naming the file for other layouts. */
CV_EXPORTS std::vector<Point3f> readPly(const std::string& path);

//! @}

}  // namespace omnivio
}  // namespace cv

#endif
