// cv::secperc - SEC perception: RGB-D frames -> objects -> touching graph -> SEC, and 3-D geometric
// reasoning (thesis 3.2.2, 3.2.3, 3.3.1), plus the synthetic RGB-D manipulation benchmark.
#ifndef OPENCV_SECPERC_HPP
#define OPENCV_SECPERC_HPP

/** @defgroup secperc SEC perception on RGB-D data

The perception half of thesis chapter 3 on top of cv::sec: organized point clouds (from a depth PNG and
pinhole intrinsics, PCD, PLY or the MANIAC layout) are split into a support plane and object segments
(supervoxels + LCCP), segments are tracked with persistent ids, touching relations are decided from
nearest-neighbour distances with a depth-dependent threshold, hysteresis and a minimum duration, and the
per-frame Semantic Event Matrices give a cv::sec::SemanticEventChain that is matched against the action
ontology. Geometric reasoning (3.2.3, Fig. 3.8) gives the forbidden approach directions between objects.

PCL is used inside the library only: the public headers take OpenCV types (organized CV_32FC3 XYZ with
NaN = invalid, CV_8UC3 colour, CV_32S labels).

A ray-cast RGB-D renderer of tabletop primitives with Kinect-class noise and scripted manipulation
actions gives the ground truth the module is tested and benchmarked on (tool `secperc_sim`).
*/

#include "opencv2/secperc/camera.hpp"
#include "opencv2/secperc/frame_io.hpp"
#include "opencv2/secperc/primitives.hpp"
#include "opencv2/secperc/renderer.hpp"
#include "opencv2/secperc/tabletop.hpp"
#include "opencv2/secperc/action_script.hpp"
#include "opencv2/secperc/support_plane.hpp"
#include "opencv2/secperc/segmentation.hpp"
#include "opencv2/secperc/relations.hpp"
#include "opencv2/secperc/tracker.hpp"
#include "opencv2/secperc/chain_builder.hpp"
#include "opencv2/secperc/hand_model.hpp"
#include "opencv2/secperc/object_split.hpp"
#include "opencv2/secperc/occlusion_join.hpp"
#include "opencv2/secperc/pipeline.hpp"
#include "opencv2/secperc/recognition.hpp"
#include "opencv2/secperc/evaluation.hpp"
#include "opencv2/secperc/sequence_files.hpp"
#include "opencv2/secperc/geometric_reasoning.hpp"

#endif
