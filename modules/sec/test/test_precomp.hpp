#ifndef OPENCV_SEC_TEST_PRECOMP_HPP
#define OPENCV_SEC_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "opencv2/sec.hpp"
#include "robovision/test/cv_error.hpp"

#include <functional>
#include <string>

namespace opencv_test {

using rv::test::cvErrorMessage;
using rv::test::throwsCvErrorNaming;

inline cv::sec::Ontology loadTestOntology() {
    return cv::sec::Ontology::load(cvtest::findDataFile("sec/ontology.yml"));
}

inline cv::sec::Scene loadTestScene(const std::string& name) {
    return cv::sec::readScene(cvtest::findDataFile("sec/" + name));
}

}  // namespace opencv_test

#endif
