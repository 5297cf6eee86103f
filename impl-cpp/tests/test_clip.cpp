// Hand-worked cases of spec/clip.md. Unless noted, the window is W = [0, 10] x [0, 10].
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "cgref/clip.h"
#include "cgref/errors.h"
#include "testing.h"

using namespace cgref;

using namespace cgtest;

namespace {

const Window W{0, 0, 10, 10};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// spec/clip.md#outcode: strict comparisons, so the border is inside.
TEST(Clip, Outcode) {
    EXPECT_EQ(outcode({5, 5}, W), 0);
    EXPECT_EQ(outcode({-1, 11}, W), TOP | LEFT);      // 9
    EXPECT_EQ(outcode({11, -1}, W), BOTTOM | RIGHT);  // 6
    EXPECT_EQ(outcode({10, 10}, W), 0);               // the corner is inside
    EXPECT_EQ(outcode({-0.0, 0}, W), 0);              // -0.0 < 0.0 is false
    EXPECT_EQ(outcode({5, std::nextafter(10.0, 11.0)}, W), TOP);
    EXPECT_EQ(error_code([] { outcode({kNaN, 0}, W); }), "invalid_argument");
    EXPECT_EQ(error_code([] { outcode({0, 0}, {0, 0, -1, 10}); }), "invalid_argument");
    // A zero-width window is valid: the segment x = 3, 0 <= y <= 10.
    EXPECT_EQ(outcode({3, 5}, {3, 0, 3, 10}), 0);
}

// spec/clip.md#cs-classify (errata 1: reject when the AND is non-zero).
TEST(Clip, CsClassify) {
    EXPECT_EQ(cs_classify({1, 1}, {9, 9}, W), CsClass::Accept);
    EXPECT_EQ(cs_classify({-5, 11}, {5, 11}, W), CsClass::Reject);  // 9 & 8 = 8
    EXPECT_EQ(cs_classify({-5, 5}, {15, 5}, W), CsClass::Clip);     // 1 & 2 = 0
    // Only comparisons: no clip domain, so a huge span is still classified.
    EXPECT_EQ(cs_classify({-1.7e308, 5}, {1.7e308, 5}, W), CsClass::Clip);
}

// (-5,5) -> (15,5): c0 = LEFT, c1 = RIGHT.
//   top:   no TOP bit, nothing.
//   left:  p0: t = (0 - -5) / (15 - -5) = 0.25, y = 5 + 0.25 * 0 = 5 -> (0, 5).
//   bottom: nothing.
//   right: p1: t = (10 - 15) / (0 - 15) = 1/3, y = 5 + t * 0 = 5 -> (10, 5).
TEST(Clip, CohenSutherlandHorizontal) {
    CohenSutherlandResult r = cohen_sutherland({-5, 5}, {15, 5}, W);
    ASSERT_TRUE(r.accepted);
    EXPECT_POINT(*r.p0, 0.0, 5.0);
    EXPECT_POINT(*r.p1, 10.0, 5.0);
    ASSERT_EQ(r.steps.size(), 2u);
    EXPECT_EQ(r.steps[0].boundary, Boundary::Left);
    EXPECT_EQ(r.steps[0].endpoint, Endpoint::P0);
    EXPECT_EQ(r.steps[1].boundary, Boundary::Right);
    EXPECT_EQ(r.steps[1].endpoint, Endpoint::P1);
    EXPECT_POINT(r.steps[1].point, 10.0, 5.0);
}

// (-5,-5) -> (15,15): c0 = BOTTOM|LEFT = 5, c1 = TOP|RIGHT = 10.
//   top:  p1: t = (10 - 15) / (-5 - 15) = 0.25, x = 15 + 0.25 * -20 = 10 -> (10, 10).
//   left: p0: t = 5 / 15 = 0.333...31 (rounded down); t * 15 = 4.99999999999999972...
//         rounds to 5.0, so y = -5 + 5 = 0 -> (0, 0).
//   bottom: both outcodes 0 -> accept with two steps.
TEST(Clip, CohenSutherlandDiagonal) {
    CohenSutherlandResult r = cohen_sutherland({-5, -5}, {15, 15}, W);
    ASSERT_TRUE(r.accepted);
    EXPECT_POINT(*r.p0, 0.0, 0.0);
    EXPECT_POINT(*r.p1, 10.0, 10.0);
    ASSERT_EQ(r.steps.size(), 2u);
    EXPECT_EQ(r.steps[0].boundary, Boundary::Top);
    EXPECT_EQ(r.steps[0].endpoint, Endpoint::P1);
    EXPECT_EQ(r.steps[1].boundary, Boundary::Left);
    EXPECT_EQ(r.steps[1].endpoint, Endpoint::P0);
}

// (-3,8) -> (2,13) lies on y = x + 11 and passes above the top-left corner.
// c0 = LEFT, c1 = TOP.
//   top:  p1: t = (10 - 13) / (8 - 13) = 0.6, x = 2 + 0.6 * -5 = 2 - 3 = -1 (0.6 * -5
//         is -2.99999999999999988..., which rounds to -3) -> (-1, 10), outcode LEFT.
//   left: both LEFT -> reject, the top step still recorded.
TEST(Clip, CohenSutherlandRejectAfterAStep) {
    CohenSutherlandResult r = cohen_sutherland({-3, 8}, {2, 13}, W);
    EXPECT_FALSE(r.accepted);
    EXPECT_FALSE(r.p0.has_value());
    EXPECT_FALSE(r.p1.has_value());
    ASSERT_EQ(r.steps.size(), 1u);
    EXPECT_EQ(r.steps[0].boundary, Boundary::Top);
    EXPECT_EQ(r.steps[0].endpoint, Endpoint::P1);
    EXPECT_POINT(r.steps[0].point, -1.0, 10.0);
}

// An accepted segment's unreplaced endpoints come back bit for bit: -0.0 survives.
TEST(Clip, CohenSutherlandKeepsNegativeZero) {
    CohenSutherlandResult r = cohen_sutherland({-0.0, 5}, {5, -0.0}, W);
    ASSERT_TRUE(r.accepted);
    EXPECT_POINT(*r.p0, -0.0, 5.0);
    EXPECT_POINT(*r.p1, 5.0, -0.0);
    EXPECT_TRUE(r.steps.empty());
}

// x1 - x0 = 3.4e308 overflows: out_of_range (spec/clip.md#clip-domain).
TEST(Clip, ClipDomain) {
    Point2 a{-1.7e308, 5}, b{1.7e308, 5};
    EXPECT_EQ(error_code([&] { cohen_sutherland(a, b, W); }), "out_of_range");
    EXPECT_EQ(error_code([&] { lb_pq(a, b, W); }), "out_of_range");
    EXPECT_EQ(error_code([&] { liang_barsky(a, b, W); }), "out_of_range");
    // xmax - x0 = 1e308 - -1e308 overflows though the segment is short.
    Window wide{-1e308, 0, 1e308, 10};
    EXPECT_EQ(error_code([&] { liang_barsky({-1e308, 5}, {-1e308, 6}, wide); }), "out_of_range");
    // Validation comes first: NaN is invalid_argument even with an overflow elsewhere.
    EXPECT_EQ(error_code([&] { lb_pq({-1.7e308, 5}, {1.7e308, kNaN}, W); }), "invalid_argument");
}

// (3,-2) -> (3,12): dx = 0, so left's p = -dx = -0.0 and right's p = +0.0.
TEST(Clip, LbPqSignOfZero) {
    auto pq = lb_pq({3, -2}, {3, 12}, W);
    EXPECT_TRUE(same_bits(pq[0].p, -0.0));  // left:   [-0.0, 3 - 0]
    EXPECT_TRUE(same_bits(pq[0].q, 3.0));
    EXPECT_TRUE(same_bits(pq[1].p, 0.0));   // right:  [0.0, 10 - 3]
    EXPECT_TRUE(same_bits(pq[1].q, 7.0));
    EXPECT_TRUE(same_bits(pq[2].p, -14.0));  // bottom: [-14, -2 - 0]
    EXPECT_TRUE(same_bits(pq[2].q, -2.0));
    EXPECT_TRUE(same_bits(pq[3].p, 14.0));  // top:    [14, 10 - -2]
    EXPECT_TRUE(same_bits(pq[3].q, 12.0));
}

// spec/clip.md#lb-rule, one row of the table each.
TEST(Clip, LbRule) {
    // q = 0, p < 0: t = 0 / -2 = -0.0, which is not > 0: no change, t keeps its sign.
    LbRuleResult r = lb_rule(-2, 0);
    EXPECT_EQ(r.action, LbAction::NoChange);
    EXPECT_TRUE(same_bits(*r.t, -0.0));
    // p = 0, q < 0: parallel and outside.
    r = lb_rule(0, -1);
    EXPECT_EQ(r.action, LbAction::Reject);
    EXPECT_FALSE(r.t.has_value());
    // p = -0.0 == 0, q = 0: parallel, on the edge.
    EXPECT_EQ(lb_rule(-0.0, 0).action, LbAction::NoChange);
    // Leaving at t = 0: 0 < 0 is false, 0 < 1: the segment shrinks to V0.
    r = lb_rule(2, 0);
    EXPECT_EQ(r.action, LbAction::ReplaceV1);
    EXPECT_TRUE(same_bits(*r.t, 0.0));
    // Entering at t = -2 / -2 = 1: not > 1, > 0: the segment shrinks to V1.
    r = lb_rule(-2, -2);
    EXPECT_EQ(r.action, LbAction::ReplaceV0);
    EXPECT_EQ(*r.t, 1.0);
    EXPECT_EQ(lb_rule(2, 2).action, LbAction::NoChange);    // leaving at t = 1
    EXPECT_EQ(lb_rule(-2, -3).action, LbAction::Reject);    // entering at 1.5
    EXPECT_EQ(lb_rule(2, -1).action, LbAction::Reject);     // leaving at -0.5
    EXPECT_EQ(lb_rule(-4, -1).action, LbAction::ReplaceV0);  // entering at 0.25
    // 1 / 5e-324 overflows.
    EXPECT_EQ(error_code([] { lb_rule(5e-324, 1); }), "out_of_range");
    EXPECT_EQ(error_code([] { lb_rule(kNaN, 1); }), "invalid_argument");
}

// (-5,5) -> (15,5): dx = 20, dy = 0.
//   left   [-20, -5]: t = 0.25 > 0  -> replace_v0, t0 = 0.25
//   right  [ 20, 15]: t = 0.75 < 1  -> replace_v1, t1 = 0.75
//   bottom [-0.0, 5], top [0, 5]: parallel and inside -> no change
//   p0 = [xmin, clamp(5 + 0.25 * 0)] = (0, 5); p1 = [xmax, 5] = (10, 5).
TEST(Clip, LiangBarskyHorizontal) {
    LiangBarskyResult r = liang_barsky({-5, 5}, {15, 5}, W);
    ASSERT_TRUE(r.accepted);
    EXPECT_EQ(*r.t0, 0.25);
    EXPECT_EQ(*r.t1, 0.75);
    EXPECT_EQ(*r.t0_boundary, Boundary::Left);
    EXPECT_EQ(*r.t1_boundary, Boundary::Right);
    EXPECT_POINT(*r.p0, 0.0, 5.0);
    EXPECT_POINT(*r.p1, 10.0, 5.0);
    EXPECT_FALSE(r.reject_boundary.has_value());
}

// (3,-2) -> (3,12): left/right parallel and inside; bottom [-14, -2] enters at
// t0 = 2/14, top [14, 12] leaves at t1 = 12/14. p0 = [clamp(3 + t0 * 0), ymin] = (3, 0),
// p1 = (3, 10).
TEST(Clip, LiangBarskyVertical) {
    LiangBarskyResult r = liang_barsky({3, -2}, {3, 12}, W);
    ASSERT_TRUE(r.accepted);
    EXPECT_TRUE(same_bits(*r.t0, -2.0 / -14.0));
    EXPECT_TRUE(same_bits(*r.t1, 12.0 / 14.0));
    EXPECT_EQ(*r.t0_boundary, Boundary::Bottom);
    EXPECT_EQ(*r.t1_boundary, Boundary::Top);
    EXPECT_POINT(*r.p0, 3.0, 0.0);
    EXPECT_POINT(*r.p1, 3.0, 10.0);
}

// (-5,5) -> (5,15) meets W only in the corner (0, 10); dx = dy = 10.
//   left   [-10, -5]: t = 0.5 -> replace_v0, t0 = 0.5
//   right  [ 10, 15]: t = 1.5, not < 1 -> no change
//   bottom [-10,  5]: t = -0.5, not > 0.5 -> no change
//   top    [ 10,  5]: t = 0.5, not < t0 = 0.5, < 1 -> replace_v1, t1 = 0.5
//   p0 = [0, clamp(5 + 0.5 * 10)] = (0, 10); p1 = [clamp(-5 + 0.5 * 10), 10] = (0, 10).
TEST(Clip, LiangBarskyCornerTouch) {
    LiangBarskyResult r = liang_barsky({-5, 5}, {5, 15}, W);
    ASSERT_TRUE(r.accepted);
    EXPECT_EQ(*r.t0, 0.5);
    EXPECT_EQ(*r.t1, 0.5);
    EXPECT_EQ(*r.t0_boundary, Boundary::Left);
    EXPECT_EQ(*r.t1_boundary, Boundary::Top);
    EXPECT_POINT(*r.p0, 0.0, 10.0);
    EXPECT_POINT(*r.p1, 0.0, 10.0);
}

// (-5,11) -> (15,11) runs above W: left and right replace t0 = 0.25, t1 = 0.75, bottom
// [-0.0, 11] changes nothing, top [0, 10 - 11 = -1] is parallel and outside: reject.
TEST(Clip, LiangBarskyReject) {
    LiangBarskyResult r = liang_barsky({-5, 11}, {15, 11}, W);
    EXPECT_FALSE(r.accepted);
    EXPECT_FALSE(r.t0 || r.t1 || r.t0_boundary || r.t1_boundary || r.p0 || r.p1);
    EXPECT_EQ(*r.reject_boundary, Boundary::Top);
}

// (-0.0,5) -> (5,5): left [-5, -0.0 - 0 = -0.0], t = -0.0 / -5 = 0.0, not > 0: no change,
// so p0 is the input itself and keeps its -0.0; every other rule is no change as well.
TEST(Clip, LiangBarskyUnclippedEndpointBitForBit) {
    LiangBarskyResult r = liang_barsky({-0.0, 5}, {5, 5}, W);
    ASSERT_TRUE(r.accepted);
    EXPECT_POINT(*r.p0, -0.0, 5.0);
    EXPECT_POINT(*r.p1, 5.0, 5.0);
    EXPECT_FALSE(r.t0_boundary || r.t1_boundary);
    EXPECT_TRUE(same_bits(*r.t0, 0.0));
    EXPECT_TRUE(same_bits(*r.t1, 1.0));
}

// Zero length outside W is rejected; on the border it is accepted as itself.
TEST(Clip, LiangBarskyZeroLength) {
    // (12,5): right [0.0, 10 - 12 = -2]: parallel and outside.
    LiangBarskyResult r = liang_barsky({12, 5}, {12, 5}, W);
    EXPECT_FALSE(r.accepted);
    EXPECT_EQ(*r.reject_boundary, Boundary::Right);
    r = liang_barsky({10, 10}, {10, 10}, W);
    ASSERT_TRUE(r.accepted);
    EXPECT_POINT(*r.p0, 10.0, 10.0);
    EXPECT_POINT(*r.p1, 10.0, 10.0);
}

// (5,5) in W to the viewport [100, 200] x [0, 50]: sx = 100 / 10 = 10, sy = 50 / 10 = 5,
// x = (5 - 0) * 10 + 100 = 150, y = (5 - 0) * 5 + 0 = 25.
TEST(Clip, WindowToViewport) {
    Window v{100, 0, 200, 50};
    EXPECT_POINT(window_to_viewport({5, 5}, W, v), 150.0, 25.0);
    // The point need not be inside: (-1, 12) -> (-10 + 100, 60) = (90, 60).
    EXPECT_POINT(window_to_viewport({-1, 12}, W, v), 90.0, 60.0);
    // w.xmin maps to 0 * sx + v.xmin: 0.0 + -0.0 = 0.0, so a -0.0 viewport edge comes out 0.0.
    EXPECT_POINT(window_to_viewport({0, 0}, W, {-0.0, -0.0, 1, 1}), 0.0, 0.0);
    EXPECT_EQ(error_code([] { window_to_viewport({0, 0}, {0, 0, 0, 1}, {0, 0, 1, 1}); }),
              "degenerate");
    EXPECT_EQ(error_code([] { window_to_viewport({0, 0}, {-1e308, 0, 1e308, 1}, {0, 0, 1, 1}); }),
              "out_of_range");  // ww = 2e308 overflows
    EXPECT_EQ(error_code([] { window_to_viewport({0, 0}, W, {1, 0, 0, 1}); }),
              "invalid_argument");  // inverted viewport
    // A zero-size viewport is valid: everything maps to (3, 4).
    EXPECT_POINT(window_to_viewport({7, 2}, W, {3, 4, 3, 4}), 3.0, 4.0);
    // sx = 1e308 / 1e-10 overflows.
    EXPECT_EQ(error_code([] { window_to_viewport({0, 0}, {0, 0, 1e-10, 1}, {0, 0, 1e308, 1}); }),
              "out_of_range");
}

}  // namespace

// spec/clip.md#lb-endpoint: an unclipped endpoint that rounding left outside is clamped.
// Right boundary: p = fl(15 + 1e17) = 1e17, q = fl(10 + 1e17) = 1e17, t = 1 ("no change").
TEST(Clip, LiangBarskyClampsAnEndpointRoundingLeftOutside) {
    LiangBarskyResult r = liang_barsky({-1e17, 5}, {15, 5}, W);
    ASSERT_TRUE(r.accepted);
    EXPECT_TRUE(same_bits(*r.t1, 1.0));
    EXPECT_FALSE(r.t1_boundary.has_value());
    EXPECT_POINT(*r.p1, 10.0, 5.0);
    // Left boundary: t = fl(-5e-324 / 20) = -0.0 becomes t1: both endpoints clamp to (0, 5).
    r = liang_barsky({-5e-324, 5}, {-20, 5}, W);
    ASSERT_TRUE(r.accepted);
    EXPECT_TRUE(same_bits(*r.t1, -0.0));
    EXPECT_POINT(*r.p0, 0.0, 5.0);
    EXPECT_POINT(*r.p1, 0.0, 5.0);
}
