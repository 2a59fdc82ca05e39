// Minimal JSON writer with string escaping for the `sec` tool (the JSON shapes of issue 3 are exact).
#ifndef SEC_TOOL_JSON_WRITER_HPP
#define SEC_TOOL_JSON_WRITER_HPP

#include <sstream>
#include <string>
#include <vector>

namespace sectool {

/** Streams compact JSON; keys and values are written in call order, commas are inserted as needed. */
class JsonWriter {
public:
    JsonWriter& beginObject();
    JsonWriter& endObject();
    JsonWriter& beginArray();
    JsonWriter& endArray();
    /** Key of the next value inside an object. */
    JsonWriter& key(const std::string& k);
    JsonWriter& value(const std::string& v);
    JsonWriter& value(const char* v) { return value(std::string(v)); }
    JsonWriter& value(long long v);
    JsonWriter& value(int v) { return value((long long)v); }
    JsonWriter& value(size_t v) { return value((long long)v); }
    JsonWriter& value(double v);
    JsonWriter& value(bool v);
    /** The text written so far. */
    std::string str() const { return out_.str(); }
    /** JSON string literal of @p s with quotes, backslashes and control characters escaped. */
    static std::string quote(const std::string& s);

private:
    void separate();
    std::ostringstream out_;
    std::vector<bool> first_;
    bool afterKey_ = false;
};

}  // namespace sectool

#endif
