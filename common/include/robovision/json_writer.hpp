// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The one JSON writer of the project's programs (issue #15): compact JSON in call order, strings escaped,
// non-finite numbers as null. Header-only and internal (not installed).
#ifndef ROBOVISION_JSON_WRITER_HPP
#define ROBOVISION_JSON_WRITER_HPP

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace rv {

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
    /** Number with a chosen printf precision (default %.4f in value(double)). */
    JsonWriter& value(double v, int decimals);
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

inline void JsonWriter::separate() {
    if (afterKey_) {
        afterKey_ = false;
        return;
    }
    if (!first_.empty()) {
        if (!first_.back()) out_ << ", ";
        first_.back() = false;
    }
}

inline JsonWriter& JsonWriter::beginObject() {
    separate();
    out_ << '{';
    first_.push_back(true);
    return *this;
}

inline JsonWriter& JsonWriter::endObject() {
    out_ << '}';
    first_.pop_back();
    return *this;
}

inline JsonWriter& JsonWriter::beginArray() {
    separate();
    out_ << '[';
    first_.push_back(true);
    return *this;
}

inline JsonWriter& JsonWriter::endArray() {
    out_ << ']';
    first_.pop_back();
    return *this;
}

inline JsonWriter& JsonWriter::key(const std::string& k) {
    separate();
    out_ << quote(k) << ": ";
    afterKey_ = true;
    return *this;
}

inline JsonWriter& JsonWriter::value(const std::string& v) {
    separate();
    out_ << quote(v);
    return *this;
}

inline JsonWriter& JsonWriter::value(long long v) {
    separate();
    out_ << v;
    return *this;
}

inline JsonWriter& JsonWriter::value(double v) {
    separate();
    if (!std::isfinite(v)) {
        out_ << "null";
        return *this;
    }
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.4f", v);
    out_ << buf;
    return *this;
}

inline JsonWriter& JsonWriter::value(bool v) {
    separate();
    out_ << (v ? "true" : "false");
    return *this;
}

inline std::string JsonWriter::quote(const std::string& s) {
    std::string q = "\"";
    for (unsigned char c : s) {
        switch (c) {
            case '"':
                q += "\\\"";
                break;
            case '\\':
                q += "\\\\";
                break;
            case '\n':
                q += "\\n";
                break;
            case '\r':
                q += "\\r";
                break;
            case '\t':
                q += "\\t";
                break;
            default:
                if (c < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof(buf), "\\u%04x", c);
                    q += buf;
                } else {
                    q += (char)c;
                }
        }
    }
    return q + "\"";
}

inline JsonWriter& JsonWriter::value(double v, int decimals) {
    separate();
    if (!std::isfinite(v)) {
        out_ << "null";
        return *this;
    }
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
    out_ << buf;
    return *this;
}

}  // namespace rv

#endif
