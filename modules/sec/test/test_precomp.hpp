#ifndef OPENCV_SEC_TEST_PRECOMP_HPP
#define OPENCV_SEC_TEST_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "opencv2/sec.hpp"

#include <functional>
#include <string>

namespace opencv_test {

/** Runs @p f and returns the cv::Exception message it throws ("" if it does not throw). */
inline std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const cv::Exception& e) {
        return e.err;
    }
    return "";
}

inline cv::sec::Ontology loadTestOntology() {
    return cv::sec::Ontology::load(cvtest::findDataFile("sec/ontology.yml"));
}

inline cv::sec::Scene loadTestScene(const std::string& name) {
    return cv::sec::readScene(cvtest::findDataFile("sec/" + name));
}

}  // namespace opencv_test

#endif
