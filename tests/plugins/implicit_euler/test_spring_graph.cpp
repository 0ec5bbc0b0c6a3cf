// The spring graph preconditioner (plugins/implicit_euler/SpringGraphPreconditioner.h) against
// a dense solve of the matrix it stands for: P = diag(diagonal) + the graph Laplacian of the
// pairs at least kStiffFraction of the heaviest, pinned rows the identity.

#include "SpringGraphPreconditioner.h"

#include <Eigen/Dense>
#include <QtTest>
#include <vector>

using namespace weft;
using namespace weft::implicit_euler;

namespace {

// P z = r solved densely, for the pairs that P keeps.
std::vector<Vec3d> denseSolve(const std::vector<std::uint32_t>& pairI,
                              const std::vector<std::uint32_t>& pairJ,
                              const std::vector<double>& weight,
                              const std::vector<double>& diagonal, const std::vector<Vec3d>& r) {
    const int n = int(diagonal.size());
    Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
    double heaviest = 0;
    for (double w : weight) heaviest = std::max(heaviest, w);
    for (int k = 0; k < n; ++k) p(k, k) = diagonal[std::size_t(k)];
    for (std::size_t e = 0; e < pairI.size(); ++e) {
        const double w = weight[e];
        if (w < SpringGraphPreconditioner::kStiffFraction * heaviest) continue;
        const int i = int(pairI[e]), j = int(pairJ[e]);
        p(i, i) += w;
        p(j, j) += w;
        p(i, j) -= w;
        p(j, i) -= w;
    }
    Eigen::MatrixXd rhs(n, 3);
    for (int k = 0; k < n; ++k) rhs.row(k) = r[std::size_t(k)].transpose();
    const Eigen::MatrixXd z = p.ldlt().solve(rhs);
    std::vector<Vec3d> out(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) out[std::size_t(k)] = z.row(k).transpose();
    return out;
}

double largestDifference(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b) {
    double largest = 0;
    for (std::size_t k = 0; k < a.size(); ++k) largest = std::max(largest, (a[k] - b[k]).norm());
    return largest;
}

}  // namespace

class TestSpringGraph : public QObject {
    Q_OBJECT
private slots:
    // A weight that grows past the stiff fraction brings its pair into P: the factor's pattern
    // changes though the pairs do not (a damping scale raised in the editor while it runs did
    // this, and the factorisation on the old pattern wrote past its arrays).
    void aPairThatBecomesStiffEntersTheFactor() {
        // A ring of six particles and a chord: pairs 0-1 ... 5-0, 0-3.
        const std::vector<std::uint32_t> pairI = {0, 1, 2, 3, 4, 5, 0};
        const std::vector<std::uint32_t> pairJ = {1, 2, 3, 4, 5, 0, 3};
        const std::vector<double> diagonal(6, 2.0);
        const std::vector<unsigned char> fixed(6, 0);
        std::vector<Vec3d> r(6);
        for (std::size_t k = 0; k < r.size(); ++k)
            r[k] = Vec3d(1.0 + double(k), -0.5 * double(k), 0.25 * double(k * k));
        SpringGraphPreconditioner graph;
        // The ring light (1 < 5 % of 1000): only the chord is in P.
        std::vector<double> weight = {1, 1, 1, 1, 1, 1, 1000};
        QVERIFY(graph.update(pairI, pairJ, weight, diagonal, fixed));
        std::vector<Vec3d> z;
        graph.apply(r, z);
        QVERIFY(largestDifference(z, denseSolve(pairI, pairJ, weight, diagonal, r)) < 1e-12);
        const std::size_t chordOnly = graph.factorNonZeros();
        // The ring as stiff as the chord: every pair in P.
        weight = {900, 900, 900, 900, 900, 900, 1000};
        QVERIFY(graph.update(pairI, pairJ, weight, diagonal, fixed));
        QVERIFY(graph.factorNonZeros() > chordOnly);
        graph.apply(r, z);
        QVERIFY(largestDifference(z, denseSolve(pairI, pairJ, weight, diagonal, r)) < 1e-12);
        // And light again.
        weight = {2, 2, 2, 2, 2, 2, 1000};
        QVERIFY(graph.update(pairI, pairJ, weight, diagonal, fixed));
        graph.apply(r, z);
        QVERIFY(largestDifference(z, denseSolve(pairI, pairJ, weight, diagonal, r)) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestSpringGraph)
#include "test_spring_graph.moc"
