#pragma once
// A minimal streaming JSON writer for `weft plugins --json` (keeps the CLI free of a JSON
// dependency; it only ever writes).

#include <string>
#include <vector>

namespace weft::cli {

class JsonWriter {
public:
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
    void null();

    const std::string& text() const { return out_; }

private:
    void separate();
    std::string out_;
    std::vector<bool> first_;  // per open container: no element written yet
    bool afterKey_ = false;
};

std::string jsonEscape(const std::string& text);

}  // namespace weft::cli
