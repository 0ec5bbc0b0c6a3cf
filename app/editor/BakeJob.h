#pragma once
// Simulation > Bake…: the document's own simulation stepped as fast as the machine allows,
// from the timeline's last frame to an end time, every step into the frame cache, on a
// thread of its own. The simulation is paused meanwhile; the window stays responsive
// (each batch of steps lets go of the simulation between two steps). Cancel stops after the
// current batch and keeps the frames baked so far: each is a state that was simulated.

#include <QObject>
#include <QString>

#include <atomic>
#include <thread>

namespace weft::editor {

class SimulationController;

class BakeJob : public QObject {
    Q_OBJECT
public:
    BakeJob(SimulationController& controller, double endTime, QObject* parent = nullptr);
    ~BakeJob() override;  // cancels and waits for the thread

    void start();
    void cancel() { cancelled_ = true; }
    // Waits for the thread to end (after cancel(): at the end of its batch).
    void wait();
    double endTime() const { return endTime_; }

Q_SIGNALS:
    // From the job's thread, queued to the receiver's: the share done, 0 to 1.
    void progressed(double fraction);
    // Once: whether the end time was reached, and a sentence for the user.
    void finished(bool complete, const QString& message);

private:
    void run();

    SimulationController& controller_;
    double endTime_;
    std::atomic<bool> cancelled_{false};
    std::thread thread_;
};

}  // namespace weft::editor
