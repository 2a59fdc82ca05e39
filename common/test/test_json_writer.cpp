// Tests of rv::JsonWriter: exact texts for nesting, escaping and non-finite numbers.
#include "robovision/json_writer.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace {

TEST(Common_JsonWriter, nests_objects_and_arrays_with_commas) {
    rv::JsonWriter j;
    j.beginObject()
        .key("a")
        .value(1)
        .key("b")
        .beginArray()
        .value("x")
        .value(true)
        .endArray()
        .key("c")
        .beginObject()
        .endObject()
        .endObject();
    EXPECT_EQ(j.str(), "{\"a\": 1, \"b\": [\"x\", true], \"c\": {}}");
}

TEST(Common_JsonWriter, escapes_strings_and_writes_non_finite_as_null) {
    rv::JsonWriter j;
    j.beginArray()
        .value("q\"b\\n\n\t\x01")
        .value(std::numeric_limits<double>::quiet_NaN())
        .value(0.5)
        .value(1.0 / 3, 2)
        .endArray();
    EXPECT_EQ(j.str(), "[\"q\\\"b\\\\n\\n\\t\\u0001\", null, 0.5000, 0.33]");
}

}  // namespace
