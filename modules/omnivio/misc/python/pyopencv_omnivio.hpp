// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// OpenCV's Python bindings (inside an OpenCV tree): the vector types of cv::omnivio's wrapped functions, which the
// generated code names vector_<Type> (as OpenCV's own modules declare theirs in misc/python).
#ifdef HAVE_OPENCV_OMNIVIO
typedef std::vector<cv::omnivio::VoFrameState> vector_VoFrameState;
#endif
