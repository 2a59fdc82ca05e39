// Scene YAML (readScene / parseScene): any text either parses or raises cv::Exception; a parsed scene
// writes back to text that parses to the same scene (README: "write-back gives the same file"), and the
// Fig. 3.9 decomposition runs on every object of it.
#include "fuzz_util.hpp"

#include <opencv2/sec.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rvfuzz::expectOnlyCvErrors([&] {
        const cv::sec::Scene scene = cv::sec::parseScene(rvfuzz::asText(data, size), "fuzz");
        const std::string text = cv::sec::formatScene(scene);
        const cv::sec::Scene again = cv::sec::parseScene(text, "fuzz round trip");
        if (cv::sec::formatScene(again) != text || !(again.sem == scene.sem)) rvfuzz::fail("scene round trip", text);
        const std::vector<int> levels = cv::sec::objectLevels(scene);
        for (int id = 0; id < scene.size(); ++id) cv::sec::decomposeAround(scene, id, levels);
    });
}
