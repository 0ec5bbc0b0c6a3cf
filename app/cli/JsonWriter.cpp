#include "JsonWriter.h"

#include <cmath>
#include <cstdio>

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

void JsonWriter::separate() {
    if (afterKey_) {
        afterKey_ = false;
        return;
    }
    if (!first_.empty()) {
        if (!first_.back()) out_ += ",";
        first_.back() = false;
    }
}

void JsonWriter::beginObject() {
    separate();
    out_ += "{";
    first_.push_back(true);
}
void JsonWriter::endObject() {
    out_ += "}";
    first_.pop_back();
}
void JsonWriter::beginArray() {
    separate();
    out_ += "[";
    first_.push_back(true);
}
void JsonWriter::endArray() {
    out_ += "]";
    first_.pop_back();
}
void JsonWriter::key(const std::string& name) {
    separate();
    out_ += jsonEscape(name) + ":";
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
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", number);
    out_ += text;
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

}  // namespace weft::cli
