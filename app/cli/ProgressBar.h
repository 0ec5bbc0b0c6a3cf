#pragma once
// A one-line progress bar on stderr, drawn only when stderr is a terminal.

#include <chrono>
#include <string>

namespace weft::cli {

class ProgressBar {
public:
    explicit ProgressBar(bool enabled);
    // fraction in [0, 1]; redraws at most ten times a second.
    void update(double fraction, const std::string& status);
    void finish();  // clears the line

private:
    bool enabled_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace weft::cli
