#include "JsonWriter.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <variant>

namespace weft::cli {

std::string jsonEscape(const std::string& text) {
    std::string out = "\"";
    for (unsigned char c : text) {
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\t': out += "\\t"; break;
        case '\r': out += "\\r"; break;
        default:
            if (c < 0x20) {
                char code[8];
                std::snprintf(code, sizeof code, "\\u%04x", c);
                out += code;
            } else {
                out += static_cast<char>(c);
            }
        }
    }
    return out + "\"";
}

void JsonWriter::newLine() {
    out_ += "\n";
    out_.append(2 * open_.size(), ' ');
}

void JsonWriter::separate(bool nested) {
    if (afterKey_) {
        afterKey_ = false;
        return;
    }
    if (open_.empty()) return;
    Open& container = open_.back();
    if (!container.empty) out_ += ",";
    container.empty = false;
    if (indent_ && (!container.array || nested)) {
        container.multiline = true;
        newLine();
    } else if (indent_ && out_.back() == ',') {
        out_ += " ";
    }
}

void JsonWriter::open(char bracket, bool array) {
    separate(true);
    out_ += bracket;
    open_.push_back({array, true, false});
}

void JsonWriter::close(char bracket) {
    const bool multiline = open_.back().multiline;
    open_.pop_back();
    if (multiline) newLine();
    out_ += bracket;
}

void JsonWriter::beginObject() { open('{', false); }
void JsonWriter::endObject() { close('}'); }
void JsonWriter::beginArray() { open('[', true); }
void JsonWriter::endArray() { close(']'); }
void JsonWriter::key(const std::string& name) {
    separate();
    out_ += jsonEscape(name) + (indent_ ? ": " : ":");
    afterKey_ = true;
}
void JsonWriter::value(const std::string& text) {
    separate();
    out_ += jsonEscape(text);
}
void JsonWriter::value(double number) {
    separate();
    if (!std::isfinite(number)) {
        out_ += "null";
        return;
    }
    // The shortest text that reads back as the same double: exact, and 1.62 rather than
    // 1.6200000000000001.
    char text[64];
    out_.append(text, std::to_chars(text, text + sizeof text, number).ptr);
}
void JsonWriter::value(long long number) {
    separate();
    out_ += std::to_string(number);
}
void JsonWriter::value(bool flag) {
    separate();
    out_ += flag ? "true" : "false";
}
void JsonWriter::null() {
    separate();
    out_ += "null";
}

void JsonWriter::value(const ParamValue& parameter) {
    struct Visitor {
        JsonWriter& json;
        void operator()(bool b) const { json.value(b); }
        void operator()(std::int64_t i) const { json.value(static_cast<long long>(i)); }
        void operator()(double d) const { json.value(d); }
        void operator()(const Vec3d& v) const {
            json.beginArray();
            for (int k = 0; k < 3; ++k) json.value(v[k]);
            json.endArray();
        }
        void operator()(const std::string& s) const { json.value(s); }
        void operator()(const IntList& list) const {
            json.beginArray();
            for (std::int64_t i : list) json.value(static_cast<long long>(i));
            json.endArray();
        }
    };
    std::visit(Visitor{*this}, parameter);
}

}  // namespace weft::cli
