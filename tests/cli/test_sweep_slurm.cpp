// `weft sweep --slurm --submit` on a real Slurm cluster of one node: munged, slurmctld and
// slurmd from Debian's packages (munge, slurm-wlm), started here in a temporary folder on
// free ports, configured from the machine itself (`slurmd -C`), and stopped at the end. The
// 6-run sweep's manifests and summary must be those of a local `weft sweep` of the same file,
// bit for bit but for the manifests' timing.
//
// Where the daemons cannot start (the packages missing, not root: slurmd starts each job as
// its user) the test says why and skips; with WEFT_REQUIRE_SLURM=1 (CI) it fails instead.

#include "TestSupport.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRandomGenerator>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <memory>
#include <vector>

using weft::test::dataPath;

namespace {

QByteArray readBytes(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

bool writeBytes(const QString& path, const QByteArray& bytes) {
    QFile file(path);
    return file.open(QIODevice::WriteOnly | QIODevice::Truncate) &&
           file.write(bytes) == bytes.size();
}

QString findProgram(const QString& name) {
    return QStandardPaths::findExecutable(name, {"/usr/sbin", "/usr/bin", "/sbin", "/bin"});
}

// A TCP port nobody listens on now: another cluster of this test may run beside this one.
int freePort() {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t size = sizeof address;
    int port = 0;
    if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
        getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) == 0)
        port = ntohs(address.sin_port);
    close(fd);
    return port;
}

QString tail(const QString& path) {
    const QStringList lines = QString::fromUtf8(readBytes(path)).trimmed().split('\n');
    return lines.mid(std::max<qsizetype>(0, lines.size() - 8)).join("\n");
}

// The three daemons, each a child of this test in the foreground, so that stopping them is
// stopping our own children.
class SlurmCluster {
public:
    ~SlurmCluster() { stop(); }

    // True once the node is idle; otherwise *why says what kept it from starting.
    bool start(QString* why) {
        for (const char* program : {"munged", "slurmctld", "slurmd", "sbatch", "sinfo", "squeue"})
            if (findProgram(program).isEmpty()) {
                *why = QString("%1 is not installed (Debian packages slurm-wlm and munge)")
                           .arg(program);
                return false;
            }
        if (geteuid() != 0) {
            *why = "slurmd must run as root to start jobs";
            return false;
        }
        if (!dir_.isValid()) {
            *why = "no temporary folder";
            return false;
        }
        const QString root = dir_.path();
        for (const char* sub : {"munge", "state", "spool", "log"}) QDir(root).mkdir(sub);
        QFile::setPermissions(root + "/munge",
                              QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        // A key of random bytes is what mungekey writes too; munged wants it readable by its
        // owner alone.
        QByteArray key(1024, '\0');
        for (char& byte : key) byte = char(QRandomGenerator::system()->bounded(256));
        if (!writeBytes(root + "/munge/munge.key", key)) {
            *why = "cannot write the munge key";
            return false;
        }
        QFile::setPermissions(root + "/munge/munge.key", QFile::ReadOwner | QFile::WriteOwner);
        socket_ = root + "/munge/munge.socket";
        startDaemon(findProgram("munged"),
                    {"-F", "-f", "--key-file=" + root + "/munge/munge.key", "--socket=" + socket_,
                     "--log-file=" + root + "/log/munged.log",
                     "--pid-file=" + root + "/munge/munged.pid",
                     "--seed-file=" + root + "/munge/munged.seed", "--num-threads=2"});
        if (!waitFor([&] { return QFile::exists(socket_); }, 10000)) {
            *why = "munged did not start: " + tail(root + "/log/munged.log") + "\n" +
                   tail(root + "/log/munged.out");
            return false;
        }

        // The node as slurmd sees this machine: its name, CPUs and memory.
        QProcess probe;
        probe.start(findProgram("slurmd"), {"-C"});
        probe.waitForFinished(20000);
        const QString node =
            QString::fromUtf8(probe.readAllStandardOutput()).split('\n').first().trimmed();
        if (!node.startsWith("NodeName=")) {
            *why = "slurmd -C did not describe the node: " + node;
            return false;
        }
        const QString host = node.section(' ', 0, 0).mid(int(strlen("NodeName=")));
        const QString conf =
            QString("ClusterName=weft\n"
                    "SlurmctldHost=%1(127.0.0.1)\n"
                    "SlurmctldPort=%2\nSlurmdPort=%3\n"
                    "SlurmUser=root\nSlurmdUser=root\n"
                    "AuthType=auth/munge\nCredType=cred/munge\n"
                    "AuthInfo=socket=%4\n"
                    "StateSaveLocation=%5/state\nSlurmdSpoolDir=%5/spool\n"
                    "SlurmctldPidFile=%5/slurmctld.pid\nSlurmdPidFile=%5/slurmd.pid\n"
                    "SlurmctldLogFile=%5/log/slurmctld.log\nSlurmdLogFile=%5/log/slurmd.log\n"
                    "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
                    "JobAcctGatherType=jobacct_gather/none\n"
                    "AccountingStorageType=accounting_storage/none\n"
                    "SchedulerType=sched/builtin\nSelectType=select/cons_tres\n"
                    "SelectTypeParameters=CR_Core\nMpiDefault=none\n"
                    "ReturnToService=2\nMailProg=/bin/true\n"
                    "%6 NodeAddr=127.0.0.1 State=UNKNOWN\n"
                    "PartitionName=weft Nodes=%1 Default=YES MaxTime=INFINITE State=UP\n")
                .arg(host)
                .arg(freePort())
                .arg(freePort())
                .arg(socket_, root, node);
        conf_ = root + "/slurm.conf";
        writeBytes(conf_, conf.toUtf8());
        startDaemon(findProgram("slurmctld"), {"-D", "-f", conf_});
        startDaemon(findProgram("slurmd"), {"-D", "-f", conf_});
        const bool idle = waitFor(
            [&] {
                QProcess sinfo;
                sinfo.setProcessEnvironment(environment());
                sinfo.start(findProgram("sinfo"), {"-h", "-o", "%T"});
                sinfo.waitForFinished(5000);
                return sinfo.readAllStandardOutput().trimmed() == "idle";
            },
            40000);
        if (!idle) {
            *why = "the node did not come up idle:\n" + tail(root + "/log/slurmctld.log") + "\n" +
                   tail(root + "/log/slurmd.log");
            return false;
        }
        return true;
    }

    void stop() {
        // slurmd first, so that no job of it outlives the controller.
        for (auto it = daemons_.rbegin(); it != daemons_.rend(); ++it) {
            QProcess& daemon = **it;
            if (daemon.state() == QProcess::NotRunning) continue;
            daemon.terminate();
            if (!daemon.waitForFinished(10000)) {
                daemon.kill();
                daemon.waitForFinished(5000);
            }
        }
        daemons_.clear();
    }

    // What a Slurm command needs to find this cluster.
    QProcessEnvironment environment() const {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("SLURM_CONF", conf_);
        return env;
    }
    bool queueEmpty() const {
        QProcess squeue;
        squeue.setProcessEnvironment(environment());
        squeue.start(findProgram("squeue"), {"-h"});
        squeue.waitForFinished(5000);
        return squeue.exitCode() == 0 && squeue.readAllStandardOutput().trimmed().isEmpty();
    }
    QString logs() const {
        return tail(dir_.path() + "/log/slurmctld.log") + "\n" +
               tail(dir_.path() + "/log/slurmd.log");
    }

    template <class Ready>
    static bool waitFor(Ready ready, int ms) {
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < ms) {
            if (ready()) return true;
            QTest::qWait(250);
        }
        return ready();
    }

private:
    void startDaemon(const QString& program, const QStringList& args) {
        auto daemon = std::make_unique<QProcess>();
        daemon->setProcessEnvironment(environment());
        // Their own log files say what went wrong; their terminal output goes beside them.
        const QString log = dir_.path() + "/log/" + QFileInfo(program).fileName() + ".out";
        daemon->setStandardOutputFile(log, QIODevice::Append);
        daemon->setStandardErrorFile(log, QIODevice::Append);
        daemon->start(program, args);
        daemon->waitForStarted(5000);
        daemons_.push_back(std::move(daemon));
    }

    QTemporaryDir dir_;
    QString socket_, conf_;
    std::vector<std::unique_ptr<QProcess>> daemons_;
};

QJsonObject withoutTiming(const QString& manifest) {
    QJsonObject object = QJsonDocument::fromJson(readBytes(manifest)).object();
    object.remove("timing");
    return object;
}

}  // namespace

class TestSweepSlurm : public QObject {
    Q_OBJECT
private slots:
    void aJobArrayGivesTheLocalSweepsResults() {
        QElapsedTimer clock;
        clock.start();
        SlurmCluster cluster;
        QString why;
        if (!cluster.start(&why)) {
            if (qEnvironmentVariableIntValue("WEFT_REQUIRE_SLURM"))
                QFAIL(qPrintable("the Slurm cluster did not start: " + why));
            QSKIP(qPrintable("no Slurm cluster here: " + why));
        }

        QTemporaryDir dir;
        QFile::copy(QString::fromStdString(dataPath("scenes/cli_small.yaml")),
                    dir.filePath("small.yaml"));
        const QString sweep = dir.filePath("sweep.yaml");
        QVERIFY(writeBytes(sweep, "weft_sweep: 1\n"
                                  "scene: small.yaml\n"
                                  "duration: 0.1\n"
                                  "vary:\n"
                                  "  springs.stiffness_scale: [0.5, 1, 2]\n"
                                  "  gravity.g: [[0, -9.81, 0], [0, -1.62, 0]]\n"
                                  "keep: [stats, last_frame]\n"));
        QProcess submit;
        submit.setProcessEnvironment(cluster.environment());
        submit.start(QString::fromUtf8(WEFT_CLI_PATH),
                     {"sweep", sweep, "--out", dir.filePath("slurm"), "--slurm", "--partition",
                      "weft", "--max-parallel", "2", "--submit"});
        QVERIFY(submit.waitForFinished(30000));
        const QString said =
            QString::fromUtf8(submit.readAllStandardOutput() + submit.readAllStandardError());
        QVERIFY2(submit.exitCode() == 0 && said.contains("submitted job array"), qPrintable(said));

        const bool finished = SlurmCluster::waitFor(
            [&] {
                return QFile::exists(dir.filePath("slurm/summary.csv")) && cluster.queueEmpty();
            },
            60000);
        QVERIFY2(finished, qPrintable("the jobs did not finish in 60 s:\n" + cluster.logs()));

        QProcess local;
        local.start(QString::fromUtf8(WEFT_CLI_PATH),
                    {"sweep", sweep, "--out", dir.filePath("local"), "--quiet"});
        QVERIFY(local.waitForFinished(60000));
        QCOMPARE(local.exitCode(), 0);

        QCOMPARE(readBytes(dir.filePath("slurm/summary.csv")),
                 readBytes(dir.filePath("local/summary.csv")));
        for (int k = 0; k < 6; ++k) {
            const QString run = QString("/run_%1").arg(k, 5, 10, QChar('0'));
            const QJsonObject slurm = withoutTiming(dir.filePath("slurm") + run + "/manifest.json");
            QCOMPARE(slurm["status"].toString(), QString("done"));
            QCOMPARE(slurm, withoutTiming(dir.filePath("local") + run + "/manifest.json"));
            for (const char* file : {"/stats.csv", "/last_frame.obj", "/scene.yaml"})
                QVERIFY2(readBytes(dir.filePath("slurm") + run + file) ==
                             readBytes(dir.filePath("local") + run + file),
                         qPrintable(run + file));
        }
        cluster.stop();
        QVERIFY2(clock.elapsed() < 110000, qPrintable(QString::number(clock.elapsed())));
    }
};

QTEST_GUILESS_MAIN(TestSweepSlurm)
#include "test_sweep_slurm.moc"
