#pragma once
// A minimal streaming JSON writer for `weft plugins --json` and the manifests of `weft sweep`
// (it only ever writes).

#include <weft/Parameter.h>

#include <string>
#include <vector>

namespace weft::cli {

class JsonWriter {
public:
    // indent: each member of an object, and each object or array in an array, on a line of
    // its own, indented by two spaces per level (for files people read, such as a sweep's
    // manifests); an array of numbers stays on one line. Otherwise all on one line.
    explicit JsonWriter(bool indent = false) : indent_(indent) {}
    void beginObject();
    void endObject();
    void beginArray();
    void endArray();
    void key(const std::string& name);
    void value(const std::string& text);
    void value(const char* text) { value(std::string(text)); }
    void value(double number);
    void value(long long number);
    void value(bool flag);
    // A parameter's value: a number, a boolean, a string, or an array for a vec3 or a list.
    void value(const ParamValue& parameter);
    void null();

    const std::string& text() const { return out_; }

private:
    struct Open {
        bool array = false;
        bool empty = true;       // no element written yet
        bool multiline = false;  // an element went on a line of its own
    };
    // Before an element; `nested`: the element is an object or an array.
    void separate(bool nested = false);
    void open(char bracket, bool array);
    void close(char bracket);
    void newLine();
    bool indent_ = false;
    std::string out_;
    std::vector<Open> open_;
    bool afterKey_ = false;
};

std::string jsonEscape(const std::string& text);

}  // namespace weft::cli
