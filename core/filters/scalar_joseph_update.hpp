#pragma once
// The two scalar measurement updates of the array Kalman engine, on one symmetric covariance
// P (n x n, column-major) and its state x (n), for z = x_j + v, var(v) = r. The dense filter
// runs them on its whole P; the block-diagonal one on the block that holds state j (see
// covariance_blocks.hpp). Size is n when known at compile time (the loops unroll and
// vectorise), else Eigen::Dynamic and n at run time.

#include <Eigen/Core>
#include <cmath>

namespace vgyro::detail {

// What the likelihood needs of one update: the innovation variance s and v^2 / s.
struct ScalarInnovation {
    double variance;
    double normalisedSquare;
};

// Scratch vectors of n entries each, so the updates allocate nothing.
struct UpdateScratch {
    double* __restrict a;
    double* __restrict k;
    double* __restrict u;
};

// Which part of the symmetric P the updates keep: all of it, or the lower triangle (row >=
// column) alone, half the work of an update; the upper one is then stale until
// mirrorLowerTriangle. Every entry kept is computed by the same operations either way, so the
// lower triangle holds the same bits.
enum class StoredPart { Full, Lower };

template <int Size> constexpr Eigen::Index updateSize(Eigen::Index n) {
    return Size == Eigen::Dynamic ? n : Size;
}

// a = P e_j. With the lower triangle only, its entries above row j are read along row j.
template <int Size, StoredPart Part>
void readColumn(const double* __restrict p, Eigen::Index size, Eigen::Index j,
                double* __restrict a) {
    const Eigen::Index n = updateSize<Size>(size);
    const Eigen::Index firstInColumn = Part == StoredPart::Lower ? j : 0;
    for (Eigen::Index i = 0; i < firstInColumn; ++i) {
        a[i] = p[i * n + j];
    }
    for (Eigen::Index i = firstInColumn; i < n; ++i) {
        a[i] = p[j * n + i];
    }
}

// The column loops below run over rows first .. n - 1 in runs of kRowRun rows, then one by one.
// GCC's -O2 vectoriser (its very-cheap cost model) widens only a loop it can replace whole, which
// a run's fixed trip count allows and a run-time one (with a scalar remainder) does not: the
// triangle's columns of n - c rows stayed scalar. (Written out in each loop: through a lambda GCC
// 12 does not vectorise them in the target clones.) Each entry gets the same operations either
// way, so the same bits.
inline constexpr Eigen::Index kRowRun = 8;

inline Eigen::Index endOfRuns(Eigen::Index first, Eigen::Index n) {
    return first + (n - first) / kRowRun * kRowRun;
}

// P += k u^T + u k^T, column by column. k_i u_j + u_i k_j is the same sum either way round,
// so P stays exactly symmetric (and the lower triangle alone holds all of it).
template <int Size, StoredPart Part>
void addSymmetricRank2(double* __restrict p, Eigen::Index size, const double* __restrict k,
                       const double* __restrict u) {
    const Eigen::Index n = updateSize<Size>(size);
    for (Eigen::Index c = 0; c < n; ++c) {
        double* __restrict column = p + c * n;
        const double uc = u[c];
        const double kc = k[c];
        const Eigen::Index first = Part == StoredPart::Lower ? c : 0;
        const Eigen::Index runsEnd = endOfRuns(first, n);
        for (Eigen::Index run = first; run < runsEnd; run += kRowRun) {
            for (Eigen::Index r = run; r < run + kRowRun; ++r) {
                column[r] += uc * k[r] + kc * u[r];
            }
        }
        for (Eigen::Index r = runsEnd; r < n; ++r) {
            column[r] += uc * k[r] + kc * u[r];
        }
    }
}

// P += m m^T, exactly symmetric.
template <int Size, StoredPart Part>
void addSymmetricRank1(double* __restrict p, Eigen::Index size, const double* __restrict m) {
    const Eigen::Index n = updateSize<Size>(size);
    for (Eigen::Index c = 0; c < n; ++c) {
        double* __restrict column = p + c * n;
        const double mc = m[c];
        const Eigen::Index first = Part == StoredPart::Lower ? c : 0;
        const Eigen::Index runsEnd = endOfRuns(first, n);
        for (Eigen::Index run = first; run < runsEnd; run += kRowRun) {
            for (Eigen::Index r = run; r < run + kRowRun; ++r) {
                column[r] += mc * m[r];
            }
        }
        for (Eigen::Index r = runsEnd; r < n; ++r) {
            column[r] += mc * m[r];
        }
    }
}

// The upper triangle from the lower one, for readers of the whole P.
template <int Size> void mirrorLowerTriangle(double* __restrict p, Eigen::Index size) {
    const Eigen::Index n = updateSize<Size>(size);
    for (Eigen::Index c = 0; c < n; ++c) {
        for (Eigen::Index r = c + 1; r < n; ++r) {
            p[r * n + c] = p[c * n + r];
        }
    }
}

// Joseph form (I - k h^T) P (I - k h^T)^T + r k k^T for h = e_j, expanded:
// P - k a^T - a k^T + s k k^T with a = P e_j, s = a_j + r, k = a / s; applied as the
// symmetric rank-2 update P + k u^T + u k^T with u = s k / 2 - a.
template <int Size, StoredPart Part = StoredPart::Full>
ScalarInnovation josephUpdate(double* __restrict p, double* __restrict x, Eigen::Index size,
                              Eigen::Index j, double z, double r, UpdateScratch scratch) {
    const Eigen::Index n = updateSize<Size>(size);
    readColumn<Size, Part>(p, n, j, scratch.a);
    const double s = scratch.a[j] + r;
    const double sInverse = 1.0 / s; // one division, not one per state
    for (Eigen::Index i = 0; i < n; ++i) {
        scratch.k[i] = scratch.a[i] * sInverse;
    }
    const double innovation = z - x[j];
    for (Eigen::Index i = 0; i < n; ++i) {
        x[i] += scratch.k[i] * innovation;
        scratch.u[i] = 0.5 * s * scratch.k[i] - scratch.a[i];
    }
    addSymmetricRank2<Size, Part>(p, n, scratch.k, scratch.u);
    return {s, innovation * innovation * sInverse};
}

// The same update for a prior covariance P + q e_j e_j^T, q the rate increment variance not
// yet added, and its square root (q is fixed for many samples, the root is not cheap). With alpha =
// P e_j, s0 = alpha_j + r: a = alpha + q e_j, s = s0 + q, k = a / s, and the Joseph form becomes P
// - k alpha^T - alpha k^T + s0 k k^T + q m m^T with m = (I - k e_j^T) e_j = (s0 e_j - alpha) / s:
// every term is bounded, nothing of size q cancels.
template <int Size, StoredPart Part = StoredPart::Full>
ScalarInnovation josephUpdateWithRateIncrement(double* __restrict p, double* __restrict x,
                                               Eigen::Index size, Eigen::Index j, double z,
                                               double r, double q, double sqrtQ,
                                               UpdateScratch scratch) {
    const Eigen::Index n = updateSize<Size>(size);
    const double* alpha = scratch.a;
    readColumn<Size, Part>(p, n, j, scratch.a);
    const double s0 = alpha[j] + r;
    const double sInverse = 1.0 / (s0 + q);
    for (Eigen::Index i = 0; i < n; ++i) {
        scratch.k[i] = alpha[i] * sInverse;
    }
    scratch.k[j] += q * sInverse;
    const double innovation = z - x[j];
    for (Eigen::Index i = 0; i < n; ++i) {
        x[i] += scratch.k[i] * innovation;
        scratch.u[i] = 0.5 * s0 * scratch.k[i] - alpha[i];
    }
    addSymmetricRank2<Size, Part>(p, n, scratch.k, scratch.u);
    // Not e_j - k: its j-th entry 1 - (alpha_j + q) / s would cancel to nothing. q m m^T as
    // (sqrt(q) m)(sqrt(q) m)^T: exactly symmetric. u is spent, so m takes its place.
    double* __restrict m = scratch.u;
    for (Eigen::Index i = 0; i < n; ++i) {
        m[i] = -alpha[i] * sInverse;
    }
    m[j] += s0 * sInverse;
    for (Eigen::Index i = 0; i < n; ++i) {
        m[i] *= sqrtQ;
    }
    addSymmetricRank1<Size, Part>(p, n, m);
    return {s0 + q, innovation * innovation * sInverse};
}

} // namespace vgyro::detail
