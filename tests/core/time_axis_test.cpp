// The time axis: stamps kept as the uniform rule only when the rule gives every stamp's bits,
// searches that agree with std::lower_bound / upper_bound on the values, spans and equality.

#include "core/model/time_axis.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <string>
#include <vector>

namespace vgyro::test {
namespace {

// Stamp k of a log written at 200 Hz from startTicks (in 5 ms ticks), as text with three
// decimals made from whole numbers only (no floating-point rule), then parsed as a reader does.
double parsedStampAt200Hz(long long startTicks, long long k) {
    const long long milliseconds = (startTicks + k) * 5;
    const std::string text = std::to_string(milliseconds / 1000) + "." +
                             std::string(milliseconds % 1000 < 100 ? "0" : "") +
                             std::string(milliseconds % 1000 < 10 ? "0" : "") +
                             std::to_string(milliseconds % 1000);
    double value = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), value);
    return value;
}

Eigen::VectorXd parsedStamps(long long startTicks, Eigen::Index count) {
    return Eigen::VectorXd::NullaryExpr(
        count, [startTicks](Eigen::Index k) { return parsedStampAt200Hz(startTicks, k); });
}

TEST(TimeAxis, ParsedEvenStampsBecomeTheRuleWithTheirBits) {
    // 5000 s at 200 Hz from t = 0, and the last hour of a 12 h log (stamps up to 43200 s).
    for (const auto& [startTicks, count] :
         std::vector<std::pair<long long, Eigen::Index>>{{0, 1'000'000}, {7'920'000, 720'000}}) {
        const Eigen::VectorXd stamps = parsedStamps(startTicks, count);
        TimeAxis axis(stamps);
        EXPECT_FALSE(axis.isUniform());
        ASSERT_TRUE(axis.compact(200.0)) << startTicks;
        EXPECT_TRUE(axis.isUniform());
        ASSERT_EQ(axis.size(), count);
        for (Eigen::Index k = 0; k < count; ++k) {
            ASSERT_EQ(axis(k), stamps(k)) << k; // exact, not near
        }
        EXPECT_EQ(axis.values(), stamps);
    }
}

TEST(TimeAxis, ARateAFewUlpsOffStillFindsTheRule) {
    // 1 / the median step of rounded stamps: 0.005 parsed is not 1/200 exactly.
    const double estimatedHz = 1.0 / (parsedStampAt200Hz(0, 3) - parsedStampAt200Hz(0, 2));
    ASSERT_NE(estimatedHz, 200.0);
    TimeAxis axis(parsedStamps(0, 100'000));
    EXPECT_TRUE(axis.compact(estimatedHz));
    EXPECT_EQ(axis.values(), parsedStamps(0, 100'000));
}

TEST(TimeAxis, StampsOffTheRuleStayAsTheyAre) {
    Eigen::VectorXd gap = parsedStamps(0, 1000);
    gap.tail(500).array() += 0.005; // one dropped sample
    Eigen::VectorXd jitter = parsedStamps(0, 1000);
    jitter(617) = std::nextafter(jitter(617), 10.0); // one stamp an ulp late
    Eigen::VectorXd rounded(3);                      // 1/3 Hz written with six decimals
    rounded << 0.0, 0.333333, 0.666667;
    for (const Eigen::VectorXd& stamps : {gap, jitter, rounded}) {
        TimeAxis axis(stamps);
        EXPECT_FALSE(axis.compact(stamps.size() == 3 ? 3.0 : 200.0));
        EXPECT_FALSE(axis.isUniform());
        EXPECT_EQ(axis.values(), stamps);
    }
    TimeAxis empty;
    EXPECT_FALSE(empty.compact(200.0));
}

TEST(TimeAxis, SearchesMatchTheStandardOnesOnTheValues) {
    std::mt19937_64 random(7);
    const TimeAxis uniform = TimeAxis::uniform(2000, 200.0, 123.0);
    const TimeAxis stored(parsedStamps(5, 2000));
    for (const TimeAxis* axis : {&uniform, &stored}) {
        const Eigen::VectorXd values = axis->values();
        std::vector<double> probes{values(0), values(1999), values(0) - 1.0, values(1999) + 1.0};
        std::uniform_int_distribution<Eigen::Index> pick(0, 1999);
        for (int i = 0; i < 200; ++i) {
            const double stamp = values(pick(random));
            probes.insert(probes.end(),
                          {stamp, std::nextafter(stamp, -1e9), std::nextafter(stamp, 1e9)});
        }
        for (const double at : probes) {
            EXPECT_EQ(lowerBoundIndex(axis->ref(), axis->size(), at),
                      std::lower_bound(values.begin(), values.end(), at) - values.begin());
            EXPECT_EQ(upperBoundIndex(axis->ref(), axis->size(), at),
                      std::upper_bound(values.begin(), values.end(), at) - values.begin());
        }
    }
}

TEST(TimeAxis, SpansKeepTheirStampsAndTheRule) {
    const TimeAxis uniform = TimeAxis::uniform(1000, 100.0);
    const TimeAxis part = uniform.segment(250, 500);
    EXPECT_TRUE(part.isUniform());
    EXPECT_EQ(part.values(), uniform.values().segment(250, 500));
    EXPECT_EQ(part, TimeAxis(uniform.values().segment(250, 500)));
    EXPECT_THROW(uniform.segment(600, 500), std::out_of_range);
    EXPECT_THROW(TimeAxis::uniform(10, 0.0), std::invalid_argument);
    EXPECT_THROW(TimeAxis::uniform(10, 100.0, 0.5), std::invalid_argument);
}

TEST(TimeAxis, BoundsAndFinitenessOfBothKinds) {
    EXPECT_EQ(TimeAxis::uniform(11, 10.0, -20.0).maxAbsS(), 2.0);
    EXPECT_TRUE(TimeAxis::uniform(11, 10.0).allFinite());
    EXPECT_TRUE(TimeAxis::uniform(11, 10.0).isNonDecreasing());
    Eigen::VectorXd bad(3);
    bad << 0.0, std::nan(""), 2.0;
    EXPECT_FALSE(TimeAxis(bad).allFinite());
    EXPECT_TRUE(std::isnan(TimeAxis(bad).maxAbsS()));
    Eigen::VectorXd falling(3);
    falling << 0.0, 2.0, 1.0;
    EXPECT_FALSE(TimeAxis(falling).isNonDecreasing());
    EXPECT_EQ(TimeAxis().maxAbsS(), 0.0);
}

} // namespace
} // namespace vgyro::test
