// Object segmentation: supervoxels + LCCP (thesis [121]) with a chromaticity split and a minimum size.
#ifndef OPENCV_SECPERC_SEGMENTATION_HPP
#define OPENCV_SECPERC_SEGMENTATION_HPP

#include <opencv2/core.hpp>

namespace cv {
namespace secperc {

//! @addtogroup secperc
//! @{

/** Parameters of segmentObjects(); the defaults and why they were chosen are in the module README. */
struct CV_EXPORTS SegmentationParams {
    float voxelResolution = 0.008f;      //!< supervoxel voxel size, metres (>= the depth noise at 1.2 m)
    float seedResolution = 0.03f;        //!< supervoxel seed spacing, metres (smaller than the smallest object)
    float colourImportance = 0.5f;       //!< supervoxel colour weight
    float spatialImportance = 1.0f;      //!< supervoxel spatial weight
    float normalImportance = 4.0f;       //!< supervoxel normal weight
    float concavityToleranceDeg = 10.f;  //!< LCCP: connections more concave than this cut segments
    float smoothnessThreshold = 0.1f;    //!< LCCP smoothness check
    bool sanityCheck = false;            //!< LCCP sanity criterion (off: with the chromaticity split it over-segments)
    int kFactor = 0;                     //!< LCCP k-factor (0: plain convexity; 1 merged the hand into objects)
    int minSupervoxelSize = 0;           //!< LCCP: supervoxels smaller than this are merged into neighbours
    float chromaSplit = 0.06f;           //!< adjacent supervoxels of one LCCP segment whose chromaticity
                                         //!< (r, g) / (r + g + b) differs by more are split apart (coplanar
                                         //!< touching objects); <= 0 disables
    int minPoints = 120;                 //!< final segments with fewer pixels get label 0
    int subsample = 1;                   //!< supervoxels + LCCP on every subsample-th pixel in x and y, the other
                                         //!< pixels take the label of the nearest of their 4 sampled corners in
                                         //!< 3-D (within one voxel); 1 = all pixels. 2 is about 30 % faster (2 px
                                         //!< at 1.5 m is 5 mm, below the 8 mm voxel) but changes LCCP's cut between
                                         //!< stacked objects, so it is not the default (see the module README)
};

/** Segments the object points of an organized cloud.
@param points organized CV_32FC3 XYZ (NaN = invalid), camera frame, camera at the origin looking along +z
@param colour CV_8UC3 of the same size (may be empty: chromaticity split off)
@param exclude CV_8UC1 of the same size, non-zero = not an object (the support plane; may be empty)
@return CV_32SC1 labels 1..K in decreasing segment size, 0 = none (NaN, excluded, too small)
CV_Error(StsBadArg) naming the parameter on bad types or sizes, an unorganized or all-NaN cloud, or
params.subsample < 1. */
CV_EXPORTS cv::Mat segmentObjects(const cv::Mat& points, const cv::Mat& colour, const cv::Mat& exclude,
                                  const SegmentationParams& params = SegmentationParams());

//! @}

}  // namespace secperc
}  // namespace cv

#endif
