// The scalar Joseph updates on the lower triangle of P (what the dense filter runs beyond 8
// gyros) against the same updates on the whole P (what the covariance blocks run, and the dense
// filter's form before and at fixed sizes): k_i u_j + u_i k_j is one sum either way round, so
// the two must give the same bits, not merely close numbers. Runs the recursion of the direct
// model's dense filter (predict, N - 1 plain updates, the rate update absorbing a huge q) on
// random covariances. And the rank updates' vectorisable loops against plain ones, bit for bit.

#include "core/filters/scalar_joseph_update.hpp"

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <gtest/gtest.h>
#include <random>
#include <string>
#include <vector>

namespace vgyro::detail {
namespace {

// A random SPD matrix, exactly symmetric (each pair of entries written from one value).
Eigen::MatrixXd randomCovariance(Eigen::Index n, std::mt19937& random, double scale) {
    std::normal_distribution<double> normal;
    Eigen::MatrixXd a(n, n);
    for (Eigen::Index i = 0; i < a.size(); ++i) {
        a.data()[i] = normal(random);
    }
    Eigen::MatrixXd p =
        scale * (a * a.transpose() / static_cast<double>(n) + Eigen::MatrixXd::Identity(n, n));
    for (Eigen::Index c = 0; c < n; ++c) {
        for (Eigen::Index r = c + 1; r < n; ++r) {
            p(c, r) = p(r, c);
        }
    }
    return p;
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// One filter's x and P with its scratch, updated on the whole P or on its lower triangle.
template <int Size, StoredPart Part> struct DenseRecursion {
    Eigen::MatrixXd p;
    Eigen::VectorXd x;
    Eigen::VectorXd a, k, u;

    DenseRecursion(const Eigen::MatrixXd& p0, const Eigen::VectorXd& x0)
        : p(p0)
        , x(x0)
        , a(x0.size())
        , k(x0.size())
        , u(x0.size()) {}

    // Predict with Q, then measurement j sees state j for j < m; the last one (the rate)
    // also absorbs the increment variance q. Returns the innovations in measurement order.
    std::vector<ScalarInnovation> sample(const Eigen::MatrixXd& q, const Eigen::VectorXd& z,
                                         const Eigen::VectorXd& r, double rateQ) {
        p += q;
        std::vector<ScalarInnovation> innovations;
        const Eigen::Index n = x.size();
        const Eigen::Index m = z.size();
        for (Eigen::Index j = 0; j < m; ++j) {
            const UpdateScratch scratch{a.data(), k.data(), u.data()};
            innovations.push_back(
                j + 1 == m
                    ? josephUpdateWithRateIncrement<Size, Part>(
                          p.data(), x.data(), n, j, z(j), r(j), rateQ, std::sqrt(rateQ), scratch)
                    : josephUpdate<Size, Part>(p.data(), x.data(), n, j, z(j), r(j), scratch));
        }
        return innovations;
    }
};

template <int Size> void expectSameBits(Eigen::Index n, unsigned seed) {
    SCOPED_TRACE("n = " + std::to_string(n));
    std::mt19937 random(seed);
    std::normal_distribution<double> normal;
    const Eigen::Index m = n - 1; // one unmeasured state, as the padded direct model has
    const Eigen::MatrixXd p0 = randomCovariance(n, random, 1e-2);
    const Eigen::MatrixXd q = randomCovariance(n, random, 1e-7);
    Eigen::VectorXd r = Eigen::VectorXd::Constant(m, 1e-4);
    r(m - 1) = 3e-5;
    Eigen::VectorXd x0(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        x0(i) = normal(random);
    }
    DenseRecursion<Size, StoredPart::Full> full(p0, x0);
    DenseRecursion<Size, StoredPart::Lower> lower(p0, x0);
    for (int sample = 0; sample < 40; ++sample) {
        Eigen::VectorXd z(m);
        for (Eigen::Index j = 0; j < m; ++j) {
            z(j) = normal(random);
        }
        const double rateQ = sample < 20 ? 1e14 : 2.5e-6; // a huge q, then a q change
        const auto fullInnovations = full.sample(q, z, r, rateQ);
        const auto lowerInnovations = lower.sample(q, z, r, rateQ);
        ASSERT_EQ(fullInnovations.size(), lowerInnovations.size());
        for (std::size_t j = 0; j < fullInnovations.size(); ++j) {
            ASSERT_TRUE(sameBits(fullInnovations[j].variance, lowerInnovations[j].variance));
            ASSERT_TRUE(sameBits(fullInnovations[j].normalisedSquare,
                                 lowerInnovations[j].normalisedSquare));
        }
        for (Eigen::Index i = 0; i < n; ++i) {
            ASSERT_TRUE(sameBits(full.x(i), lower.x(i))) << "sample " << sample << ", x_" << i;
        }
        Eigen::MatrixXd mirrored = lower.p;
        mirrorLowerTriangle<Size>(mirrored.data(), n);
        for (Eigen::Index c = 0; c < n; ++c) {
            for (Eigen::Index row = 0; row < n; ++row) {
                // The whole-P update keeps P exactly symmetric, which is what makes the lower
                // triangle enough.
                ASSERT_TRUE(sameBits(full.p(row, c), full.p(c, row)));
                ASSERT_TRUE(sameBits(full.p(row, c), mirrored(row, c)))
                    << "sample " << sample << ", P(" << row << ", " << c << ")";
            }
        }
    }
}

TEST(ScalarJosephUpdate, LowerTriangleGivesTheBitsOfTheWholeCovariance) {
    expectSameBits<8>(8, 1);                // fixed size, as the padded N = 6 and 7 direct models
    expectSameBits<Eigen::Dynamic>(9, 2);   // run-time size
    expectSameBits<Eigen::Dynamic>(65, 3);  // N = 64 gyros
    expectSameBits<Eigen::Dynamic>(257, 4); // N = 256 gyros
}

// The rank updates' loops (runs of kRowRun rows, then a tail) against one plain loop per entry:
// the same bits at every size, whatever the split of a column into runs and tail.
template <StoredPart Part> void expectPlainLoopBits(Eigen::Index n, std::mt19937& random) {
    SCOPED_TRACE("n = " + std::to_string(n) + (Part == StoredPart::Lower ? ", lower" : ", full"));
    std::normal_distribution<double> normal;
    const auto randomVector = [&] {
        Eigen::VectorXd v(n);
        for (Eigen::Index i = 0; i < n; ++i) {
            v(i) = normal(random);
        }
        return v;
    };
    const Eigen::VectorXd k = randomVector();
    const Eigen::VectorXd u = randomVector();
    const Eigen::MatrixXd p0 = randomCovariance(n, random, 1.0);
    Eigen::MatrixXd rank2 = p0;
    Eigen::MatrixXd rank1 = p0;
    addSymmetricRank2<Eigen::Dynamic, Part>(rank2.data(), n, k.data(), u.data());
    addSymmetricRank1<Eigen::Dynamic, Part>(rank1.data(), n, k.data());
    for (Eigen::Index c = 0; c < n; ++c) {
        for (Eigen::Index r = 0; r < n; ++r) {
            const bool kept = Part == StoredPart::Full || r >= c;
            const double plain2 = kept ? p0(r, c) + (u(c) * k(r) + k(c) * u(r)) : p0(r, c);
            const double plain1 = kept ? p0(r, c) + k(c) * k(r) : p0(r, c);
            ASSERT_TRUE(sameBits(rank2(r, c), plain2)) << "P(" << r << ", " << c << ")";
            ASSERT_TRUE(sameBits(rank1(r, c), plain1)) << "P(" << r << ", " << c << ")";
        }
    }
}

TEST(ScalarJosephUpdate, RankUpdatesGiveThePlainLoopsBits) {
    std::mt19937 random(5);
    for (Eigen::Index n = 1; n <= 3 * kRowRun + 1; ++n) {
        expectPlainLoopBits<StoredPart::Full>(n, random);
        expectPlainLoopBits<StoredPart::Lower>(n, random);
    }
    expectPlainLoopBits<StoredPart::Lower>(257, random);
}

TEST(ScalarJosephUpdate, MirrorCopiesTheLowerTriangleUpward) {
    Eigen::MatrixXd p(3, 3);
    p << 1, -7, -8, //
        2, 4, -9,   //
        3, 5, 6;
    mirrorLowerTriangle<3>(p.data(), 3);
    Eigen::MatrixXd expected(3, 3);
    expected << 1, 2, 3, //
        2, 4, 5,         //
        3, 5, 6;
    EXPECT_EQ(p, expected);
}

} // namespace
} // namespace vgyro::detail
