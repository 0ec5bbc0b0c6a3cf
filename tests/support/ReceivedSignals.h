#pragma once
// The emissions of a signal as the test's own (main) thread receives them, for signals that
// the editor's simulation thread emits.
//
// QSignalSpy connects directly, so it appends on the emitting thread while the test reads it
// on the main thread: a data race (ThreadSanitizer reports it). ReceivedSignals lives on the
// main thread and connects automatically, as the editor's own widgets do: an emission from
// the worker is queued and recorded when the main thread's event loop runs (QTRY_* and
// QTest::qWait run it), one from the main thread is recorded at once.

#include <QObject>
#include <tuple>
#include <type_traits>
#include <vector>

namespace weft::test {

template <typename... Args>
class ReceivedSignals : public QObject {
public:
    template <typename Sender, typename Signal>
    ReceivedSignals(const Sender* sender, Signal signal) {
        connect(sender, signal, this, [this](Args... args) { emissions.emplace_back(args...); });
    }

    int count() const { return int(emissions.size()); }
    // The first argument of emission k.
    const auto& first(int k = 0) const { return std::get<0>(emissions.at(k)); }

    std::vector<std::tuple<std::decay_t<Args>...>> emissions;
};

}  // namespace weft::test
