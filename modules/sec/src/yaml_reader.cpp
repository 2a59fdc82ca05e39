// Recursive-descent reader of the YAML subset in yaml_reader.hpp. Every loop consumes input or stops, and
// the recursion is bounded by YamlLimits::maxDepth, so no input can hang it or overflow the stack (issue #17).
#include "precomp.hpp"

#include <climits>
#include <cstring>
#include <set>

namespace cv {
namespace sec {
namespace detail {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool isFlowIndicator(char c) { return c != '\0' && std::strchr(",[]{}", c) != nullptr; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

size_t skipDigits(const std::string& s, size_t i) {
    while (i < s.size() && isDigit(s[i])) ++i;
    return i;
}

/** [+-]?(digits[.digits]|.digits)([eE][+-]?digits)?, the plain scalars cv::FileStorage reads as numbers. */
bool isNumber(const std::string& s) {
    size_t i = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
    const size_t intEnd = skipDigits(s, i);
    size_t end = intEnd;
    bool digits = intEnd > i;
    if (end < s.size() && s[end] == '.') {
        const size_t fracEnd = skipDigits(s, end + 1);
        digits = digits || fracEnd > end + 1;
        end = fracEnd;
    }
    if (!digits) return false;
    if (end < s.size() && (s[end] == 'e' || s[end] == 'E')) {
        size_t e = end + 1;
        e += e < s.size() && (s[e] == '+' || s[e] == '-');
        const size_t expEnd = skipDigits(s, e);
        if (expEnd == e) return false;
        end = expEnd;
    }
    return end == s.size();
}

/** Decimal integer in int range; false for anything else. */
bool parseInt(const std::string& s, int& value) {
    const bool negative = !s.empty() && s[0] == '-';
    size_t i = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
    if (i == s.size() || skipDigits(s, i) != s.size()) return false;
    long long v = 0;
    for (; i < s.size(); ++i) {
        v = v * 10 + (s[i] - '0');
        if (v > (long long)INT_MAX + 1) return false;
    }
    v = negative ? -v : v;
    if (v > INT_MAX || v < INT_MIN) return false;
    value = (int)v;
    return true;
}

/** A character for an error message: 'x', or its byte value when it is not printable ASCII. */
std::string describe(char c) {
    return c > 0x20 && c < 0x7F ? std::string("'") + c + "'" : cv::format("byte 0x%02X", (unsigned char)c);
}

void appendUtf8(std::string& out, unsigned long cp) {
    if (cp < 0x80) {
        out += (char)cp;
    } else if (cp < 0x800) {
        out += (char)(0xC0 | (cp >> 6));
        out += (char)(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += (char)(0xE0 | (cp >> 12));
        out += (char)(0x80 | ((cp >> 6) & 0x3F));
        out += (char)(0x80 | (cp & 0x3F));
    } else {
        out += (char)(0xF0 | (cp >> 18));
        out += (char)(0x80 | ((cp >> 12) & 0x3F));
        out += (char)(0x80 | ((cp >> 6) & 0x3F));
        out += (char)(0x80 | (cp & 0x3F));
    }
}

class Parser {
public:
    Parser(const std::string& text, const std::string& source) : s_(text), source_(source) {}

    YamlNode document() {
        if (s_.compare(0, 3, "\xEF\xBB\xBF") == 0)  // UTF-8 byte order mark
            pos_ = lineStart_ = 3;
        toNextContent();
        while (!atEnd() && column() == 0 && peek() == '%')  // directives: %YAML:1.0 (cv::FileStorage), %YAML 1.2
            skipToLineEnd(), toNextContent();
        if (atMarker("---")) {
            advanceBy(3);
            skipBlanksAndComment();
            if (atLineBreak()) toNextContent();
        }
        YamlNode root = make(YamlNode::NONE);
        if (atBlockContent()) root = blockNode();
        if (atBlockContent()) fail("text after the end of the document (wrong indentation?)");
        if (atMarker("...")) {
            advanceBy(3);
            finishLine();
            toNextContent();
        }
        if (!atEnd()) fail("a second document (a file holds one)");
        return root;
    }

private:
    const std::string& s_;
    const std::string& source_;
    size_t pos_ = 0;
    size_t lineStart_ = 0;
    int line_ = 1;
    int depth_ = 0;
    size_t nodes_ = 0;
    std::vector<std::string> path_;  // keys and entry numbers down to the node being read, for errors

    /** Counts one nesting level for the lifetime of a collection being read. */
    struct Nesting {
        explicit Nesting(Parser& p) : parser(p) {
            if (++parser.depth_ > YamlLimits::maxDepth)
                parser.fail(cv::format("collections nested deeper than %d levels", YamlLimits::maxDepth));
        }
        ~Nesting() { --parser.depth_; }
        Parser& parser;
    };

    /** Keeps the key or entry being read on the error path. */
    struct PathEntry {
        PathEntry(Parser& p, const std::string& name) : parser(p) { parser.path_.push_back(name); }
        ~PathEntry() { parser.path_.pop_back(); }
        Parser& parser;
    };

    [[noreturn]] void fail(const std::string& what) const {
        std::string at;
        for (const std::string& p : path_) at += (at.empty() ? "" : "/") + p;
        CV_Error(cv::Error::StsBadArg,
                 cv::format("%s: line %d: not valid YAML: %s", source_.c_str(), line_, what.c_str()) +
                     (at.empty() ? "" : " (at key '" + at + "')"));
    }

    YamlNode make(YamlNode::Kind kind) {
        if (++nodes_ > YamlLimits::maxNodes) fail(cv::format("more than %zu values", YamlLimits::maxNodes));
        YamlNode n;
        n.kind = kind;
        n.line = line_;
        return n;
    }

    // ---- cursor
    bool atEnd() const { return pos_ >= s_.size(); }
    char peek(size_t k = 0) const { return pos_ + k < s_.size() ? s_[pos_ + k] : '\0'; }
    int column() const { return (int)(pos_ - lineStart_); }
    bool atLineBreak() const { return atEnd() || peek() == '\n'; }
    bool blankOrBreakAt(size_t k) const {
        return pos_ + k >= s_.size() || s_[pos_ + k] == '\n' || isBlank(s_[pos_ + k]);
    }
    bool atSeqEntry() const { return peek() == '-' && blankOrBreakAt(1); }
    bool atMarker(const char* marker) const {
        return column() == 0 && s_.compare(pos_, 3, marker) == 0 && blankOrBreakAt(3);
    }
    bool atBlockContent() const { return !atEnd() && !atMarker("---") && !atMarker("..."); }
    bool atComment() const { return peek() == '#' && (pos_ == lineStart_ || isBlank(s_[pos_ - 1])); }

    void advance() {
        if (s_[pos_] == '\n') {
            ++line_;
            lineStart_ = pos_ + 1;
        }
        ++pos_;
    }
    void advanceBy(int n) {
        for (int i = 0; i < n; ++i) advance();
    }
    void skipBlanks() {
        while (!atEnd() && isBlank(peek())) advance();
    }
    void skipToLineEnd() {
        while (!atLineBreak()) advance();
    }
    void skipBlanksAndComment() {
        skipBlanks();
        if (atComment()) skipToLineEnd();
    }
    /** After a value: only blanks and a comment may follow on its line. */
    void finishLine() {
        skipBlanksAndComment();
        if (!atLineBreak()) fail("unexpected " + describe(peek()) + " after the value");
    }
    /** From a line end, past blank and comment lines to the first content character (or the end). */
    void toNextContent() {
        for (;;) {
            skipBlanksAndComment();
            if (atEnd() || peek() != '\n') break;
            advance();
        }
        for (size_t p = lineStart_; p < pos_ && !atEnd(); ++p)
            if (s_[p] == '\t') fail("tab in the indentation (YAML indents with spaces)");
    }
    /** Spaces, line breaks and comments inside [...] and {...}. */
    void skipFlowSpace() {
        for (;;) {
            if (!atEnd() && (isBlank(peek()) || peek() == '\n'))
                advance();
            else if (atComment())
                skipToLineEnd();
            else
                return;
        }
    }

    // ---- scalars
    /** May a plain scalar start at pos_ + k? (YAML indicators may not start one.) */
    bool plainMayStart(size_t k, bool flow) const {
        const char c = peek(k);
        if (c == '\0' || c == '\n' || std::strchr("[]{},#&*!|>%@`'\"", c)) return false;
        return !((c == '-' || c == '?' || c == ':') &&
                 (blankOrBreakAt(k + 1) || (flow && isFlowIndicator(peek(k + 1)))));
    }
    [[noreturn]] void failNoScalar() const {
        const char c = peek();
        if (atLineBreak()) fail("a value is missing");
        if (c != '\0' && std::strchr("&*!|>", c))
            fail(cv::format("'%c': anchors, aliases, tags and block scalars are not supported", c));
        fail("unexpected " + describe(c));
    }
    /** Plain scalar up to ": ", " #", the line end and, in flow context, ,[]{}; trailing blanks dropped. */
    std::string plainText(bool flow) {
        if (!plainMayStart(0, flow)) failNoScalar();
        const size_t start = pos_;
        size_t end = pos_;
        while (!atLineBreak()) {
            const char c = peek();
            if (c == ':' && (blankOrBreakAt(1) || (flow && isFlowIndicator(peek(1))))) break;
            if (atComment() || (flow && isFlowIndicator(c))) break;
            advance();
            if (!isBlank(c)) end = pos_;
        }
        return s_.substr(start, end - start);
    }
    unsigned long hexDigits(int count) {
        unsigned long v = 0;
        for (int i = 0; i < count; ++i) {
            const char c = peek();
            const int d = isDigit(c)             ? c - '0'
                          : c >= 'a' && c <= 'f' ? c - 'a' + 10
                          : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                 : -1;
            if (d < 0) fail(cv::format("escape needs %d hex digits", count));
            v = v * 16 + (unsigned long)d;
            advance();
        }
        return v;
    }
    /** The character after a backslash in a "double-quoted" scalar (the escapes cv::FileStorage writes and YAML's). */
    void escape(std::string& out) {
        if (atLineBreak()) fail("'\\' at the end of a line (quoted values stay on one line)");
        const char e = peek();
        advance();
        static const char plainEscapes[] = "\"\\/' ";
        if (e != '\0' && std::strchr(plainEscapes, e)) {
            out += e;
            return;
        }
        unsigned long cp = 0;
        switch (e) {
            case 'n':
                cp = '\n';
                break;
            case 't':
                cp = '\t';
                break;
            case 'r':
                cp = '\r';
                break;
            case 'x':
                cp = hexDigits(2);
                break;
            case 'u':
                cp = hexDigits(4);
                break;
            case 'U':
                cp = hexDigits(8);
                break;
            default:
                fail(cv::format("unknown escape '\\%c'", e));
        }
        // the same rule as for raw text (requireText): no NUL or other control characters, valid code points
        if ((cp < 0x20 && cp != '\t' && cp != '\n' && cp != '\r') || cp == 0x7F || (cp >= 0xD800 && cp <= 0xDFFF) ||
            cp > 0x10FFFF)
            fail(cv::format("escape gives U+%04lX, not a text character", cp));
        appendUtf8(out, cp);
    }
    /** 'single' ('' is a quote) or "double" (backslash escapes) quoted scalar on one line. */
    std::string quotedText() {
        const char quote = peek();
        advance();
        std::string out;
        for (;;) {
            if (atLineBreak()) fail(cv::format("%c-quoted value not closed on its line", quote));
            const char c = peek();
            advance();
            if (c == quote && quote == '\'' && peek() == '\'') {
                out += '\'';
                advance();
            } else if (c == quote) {
                return out;
            } else if (c == '\\' && quote == '"') {
                escape(out);
            } else {
                out += c;
            }
        }
    }
    YamlNode scalar(bool flow) {
        YamlNode n = make(YamlNode::SCALAR);
        n.plain = peek() != '"' && peek() != '\'';
        n.text = n.plain ? plainText(flow) : quotedText();
        return n;
    }

    // ---- flow collections
    YamlNode flowNode() { return peek() == '[' || peek() == '{' ? flowCollection() : scalar(true); }
    std::string flowKey() {
        if (peek() == '[' || peek() == '{') fail("a collection as a key is not supported");
        const std::string key = peek() == '"' || peek() == '\'' ? quotedText() : plainText(true);
        skipFlowSpace();
        if (peek() != ':') fail("expected ':' after the key '" + key + "'");
        advance();
        return key;
    }
    YamlNode flowCollection() {
        Nesting nesting(*this);
        const char open = peek(), close = open == '[' ? ']' : '}';
        const int openLine = line_;
        YamlNode node = make(open == '[' ? YamlNode::SEQ : YamlNode::MAP);
        advance();
        std::set<std::string> keys;
        for (;;) {
            skipFlowSpace();
            if (atEnd()) fail(cv::format("'%c' of line %d is not closed", open, openLine));
            if (peek() == close) {
                advance();
                return node;
            }
            if (open == '[') {
                PathEntry entry(*this, std::to_string(node.items.size()));
                node.items.push_back(flowNode());
            } else {
                const std::string key = flowKey();
                if (!keys.insert(key).second) fail("duplicated key '" + key + "'");
                PathEntry entry(*this, key);
                skipFlowSpace();
                node.items.push_back(peek() == ',' || peek() == '}' ? make(YamlNode::NONE) : flowNode());
                node.items.back().key = key;
            }
            skipFlowSpace();
            if (peek() == ',')
                advance();
            else if (!atEnd() && peek() != close)
                fail(cv::format("expected ',' or '%c', found ", close) + describe(peek()));
        }
    }

    // ---- block collections: each returns with the cursor on the next content line (toNextContent)
    /** Is the text at the cursor a block map key (a scalar, then ':' and a blank or the line end)? */
    bool keyAhead() const {
        size_t p = pos_;
        const char c = peek();
        if (c == '"' || c == '\'') {
            // the closing quote as quotedText() finds it: \x escapes in "...", '' in '...'
            for (++p; p < s_.size() && s_[p] != '\n'; ++p) {
                const bool pair = p + 1 < s_.size() && s_[p + 1] != '\n' &&
                                  ((c == '"' && s_[p] == '\\') || (c == '\'' && s_[p] == c && s_[p + 1] == c));
                if (pair)
                    ++p;
                else if (s_[p] == c)
                    break;
            }
            if (p >= s_.size() || s_[p] != c) return false;
            for (++p; p < s_.size() && isBlank(s_[p]);) ++p;
            return p < s_.size() && s_[p] == ':' && blankOrBreakAt(p + 1 - pos_);
        }
        if (!plainMayStart(0, false)) return false;
        for (++p; p < s_.size() && s_[p] != '\n'; ++p) {
            if (s_[p] == ':' && blankOrBreakAt(p + 1 - pos_)) return true;
            if (s_[p] == '#' && isBlank(s_[p - 1])) return false;
        }
        return false;
    }
    YamlNode blockNode() {
        if (atSeqEntry()) return blockSeq(column());
        if (keyAhead()) return blockMap(column());
        return inlineValue();
    }
    /** A flow collection or a scalar, alone on the rest of its line. */
    YamlNode inlineValue() {
        YamlNode n = peek() == '[' || peek() == '{' ? flowCollection() : scalar(false);
        finishLine();
        toNextContent();
        return n;
    }
    /** The value after "- " or "key:" (@p afterKey): on the same line (where only a sequence entry may hold
        a block map or sequence), or the block on the following lines indented more than @p indent (a
        sequence may also sit at @p indent under a key); none if neither. */
    YamlNode blockValue(int indent, bool afterKey) {
        skipBlanksAndComment();
        if (!atLineBreak()) return afterKey ? inlineValue() : blockNode();
        const int emptyLine = line_;
        toNextContent();
        if (atBlockContent() && (column() > indent || (afterKey && column() == indent && atSeqEntry())))
            return blockNode();
        YamlNode none = make(YamlNode::NONE);
        none.line = emptyLine;
        return none;
    }
    void checkBlockEnd(int indent) const {
        if (atBlockContent() && column() > indent)
            fail(
                cv::format("wrong indentation (column %d, the block above is at column %d)", column() + 1, indent + 1));
    }
    YamlNode blockSeq(int indent) {
        Nesting nesting(*this);
        YamlNode seq = make(YamlNode::SEQ);
        while (atBlockContent() && column() == indent && atSeqEntry()) {
            PathEntry entry(*this, std::to_string(seq.items.size()));
            advance();  // '-'
            seq.items.push_back(blockValue(indent, false));
        }
        checkBlockEnd(indent);
        return seq;
    }
    std::string blockKey() {
        if (atSeqEntry()) fail("a sequence entry where a key was expected");
        if (!keyAhead()) fail("expected a key followed by ':'");
        const std::string key = peek() == '"' || peek() == '\'' ? quotedText() : plainText(false);
        skipBlanks();
        advance();  // ':' (keyAhead checked it)
        return key;
    }
    YamlNode blockMap(int indent) {
        Nesting nesting(*this);
        YamlNode map = make(YamlNode::MAP);
        std::set<std::string> keys;
        while (atBlockContent() && column() == indent) {
            const std::string key = blockKey();
            if (!keys.insert(key).second) fail("duplicated key '" + key + "'");
            PathEntry entry(*this, key);
            map.items.push_back(blockValue(indent, true));
            map.items.back().key = key;
        }
        checkBlockEnd(indent);
        return map;
    }
};

}  // namespace

bool YamlNode::isString() const { return kind == SCALAR && !(plain && isNumber(text)); }

bool YamlNode::isInt() const {
    int v = 0;
    return kind == SCALAR && plain && parseInt(text, v);
}

int YamlNode::toInt() const {
    int v = 0;
    if (kind != SCALAR || !plain || !parseInt(text, v))
        CV_Error(cv::Error::StsBadArg,
                 cv::format("YamlNode::toInt: line %d: '%s' is not an integer", line, text.c_str()));
    return v;
}

const YamlNode& YamlNode::operator[](const std::string& name) const {
    static const YamlNode none;
    if (kind == MAP)
        for (const YamlNode& item : items)
            if (item.key == name) return item;
    return none;
}

YamlNode parseYaml(const std::string& text, const std::string& source) {
    if (text.size() > YamlLimits::maxBytes)
        CV_Error(cv::Error::StsBadArg, cv::format("%s: %zu bytes, more than the %zu a YAML file may have",
                                                  source.c_str(), text.size(), YamlLimits::maxBytes));
    return Parser(text, source).document();
}

}  // namespace detail
}  // namespace sec
}  // namespace cv
