// Ontology YAML (Ontology::parse): any text either parses or raises cv::Exception; every parsed action is
// found again under its own (unique) name.
#include "fuzz_util.hpp"

#include <opencv2/sec.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rvfuzz::expectOnlyCvErrors([&] {
        const cv::sec::Ontology ontology = cv::sec::Ontology::parse(rvfuzz::asText(data, size), "fuzz");
        for (size_t i = 0; i < ontology.actions().size(); ++i)
            if (ontology.find(ontology.actions()[i].name) != (int)i)
                rvfuzz::fail("ontology lookup", ontology.actions()[i].name);
    });
}
