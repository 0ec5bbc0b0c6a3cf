// The command line's SHA-256 (app/cli/Sha256.cpp, compiled into this test), against the
// test vectors of FIPS 180-4 (NIST's examples: "abc", the two-block messages, a million 'a')
// and against Qt's implementation for every length around the block boundaries, fed whole
// and in pieces.

#include "Sha256.h"

#include <QCryptographicHash>
#include <QRandomGenerator>
#include <QtTest>

#include <fstream>

using weft::cli::Sha256;
using weft::cli::sha256Hex;

class TestSha256 : public QObject {
    Q_OBJECT
private slots:
    void theStandardsVectors() {
        QCOMPARE(sha256Hex(""),
                 std::string("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"));
        QCOMPARE(sha256Hex("abc"),
                 std::string("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
        QCOMPARE(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
                 std::string("248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"));
        QCOMPARE(sha256Hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmno"
                           "ijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
                 std::string("cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1"));
        QCOMPARE(sha256Hex(std::string(1000000, 'a')),
                 std::string("cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0"));
    }

    void agreesWithQtAtEveryLengthWholeOrInPieces() {
        QRandomGenerator random(18);
        for (int length = 0; length <= 300; ++length) {
            std::string bytes(std::size_t(length), '\0');
            for (char& c : bytes) c = char(random.bounded(256));
            const QByteArray expected = QCryptographicHash::hash(QByteArray(bytes.data(), length),
                                                                 QCryptographicHash::Sha256)
                                            .toHex();
            QCOMPARE(QByteArray::fromStdString(sha256Hex(bytes)), expected);
            Sha256 pieces;
            for (std::size_t at = 0; at < bytes.size();) {
                const std::size_t take =
                    std::min<std::size_t>(bytes.size() - at, 1 + random.bounded(70));
                pieces.add(bytes.data() + at, take);
                at += take;
            }
            const auto digest = pieces.finish();
            QCOMPARE(QByteArray(reinterpret_cast<const char*>(digest.data()), 32).toHex(),
                     expected);
        }
    }

    void aFileAndAMissingOne() {
        const QString path = QDir::temp().filePath("weft_sha256_test.bin");
        {
            std::ofstream out(path.toStdString(), std::ios::binary);
            out << std::string(200000, 'x');
        }
        const auto digest = weft::cli::sha256OfFile(path.toStdString());
        QVERIFY(digest);
        QCOMPARE(*digest, sha256Hex(std::string(200000, 'x')));
        QFile::remove(path);
        QVERIFY(!weft::cli::sha256OfFile(path.toStdString()));
    }
};

QTEST_GUILESS_MAIN(TestSha256)
#include "test_sha256.moc"
