//! 2D line clipping (spec/clip.md): one function per section, in the spec's operation
//! order. y points up (the top edge is `ymax`) and the window is closed: a point on the
//! border is inside.

use crate::errors::{CgError, Result};
use crate::numerics::{clamp, clamp_between};

/// A point `[x, y]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point2 {
    pub x: f64,
    pub y: f64,
}

impl Point2 {
    pub const fn new(x: f64, y: f64) -> Self {
        Point2 { x, y }
    }
}

/// An axis-aligned rectangle, y up; also used for viewports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    pub xmin: f64,
    pub ymin: f64,
    pub xmax: f64,
    pub ymax: f64,
}

impl Window {
    pub const fn new(xmin: f64, ymin: f64, xmax: f64, ymax: f64) -> Self {
        Window { xmin, ymin, xmax, ymax }
    }
}

/// Outcode bits (spec/clip.md#outcode; errata 3 on the slide's numbering).
pub const TOP: u32 = 8;
pub const BOTTOM: u32 = 4;
pub const RIGHT: u32 = 2;
pub const LEFT: u32 = 1;

/// One of the window's four boundaries.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Boundary {
    Top,
    Left,
    Bottom,
    Right,
}

impl Boundary {
    pub fn as_str(self) -> &'static str {
        match self {
            Boundary::Top => "top",
            Boundary::Left => "left",
            Boundary::Bottom => "bottom",
            Boundary::Right => "right",
        }
    }

    /// The outcode bit of the region beyond this boundary.
    pub fn bit(self) -> u32 {
        match self {
            Boundary::Top => TOP,
            Boundary::Left => LEFT,
            Boundary::Bottom => BOTTOM,
            Boundary::Right => RIGHT,
        }
    }
}

/// Cohen–Sutherland's order, slide "Cohen-Sutherland continued".
pub const CS_BOUNDARIES: [Boundary; 4] =
    [Boundary::Top, Boundary::Left, Boundary::Bottom, Boundary::Right];

/// The order of `lb_pq`'s pairs and of Liang–Barsky's loop.
pub const LB_BOUNDARIES: [Boundary; 4] =
    [Boundary::Left, Boundary::Right, Boundary::Bottom, Boundary::Top];

/// Which input endpoint a Cohen–Sutherland step replaced.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Endpoint {
    P0,
    P1,
}

impl Endpoint {
    pub fn as_str(self) -> &'static str {
        match self {
            Endpoint::P0 => "p0",
            Endpoint::P1 => "p1",
        }
    }
}

/// The outcome of the trivial test (spec/clip.md#cs-classify).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Classification {
    Accept,
    Reject,
    Clip,
}

impl Classification {
    pub fn as_str(self) -> &'static str {
        match self {
            Classification::Accept => "accept",
            Classification::Reject => "reject",
            Classification::Clip => "clip",
        }
    }
}

/// The action of one Liang–Barsky rule (spec/clip.md#lb-rule).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LbAction {
    ReplaceV0,
    ReplaceV1,
    NoChange,
    Reject,
}

impl LbAction {
    pub fn as_str(self) -> &'static str {
        match self {
            LbAction::ReplaceV0 => "replace_v0",
            LbAction::ReplaceV1 => "replace_v1",
            LbAction::NoChange => "no_change",
            LbAction::Reject => "reject",
        }
    }
}

// spec/clip.md#validation

/// Both coordinates finite, else `invalid_argument` (spec/clip.md#validation).
pub fn validate_point(p: Point2, name: &str) -> Result<()> {
    if !(p.x.is_finite() && p.y.is_finite()) {
        return Err(CgError::invalid(format!("{name} has a non-finite coordinate")));
    }
    Ok(())
}

/// Four finite bounds, not inverted, else `invalid_argument` (spec/clip.md#validation).
/// A zero-width or zero-height window is valid.
pub fn validate_window(w: Window, name: &str) -> Result<()> {
    if ![w.xmin, w.ymin, w.xmax, w.ymax].iter().all(|v| v.is_finite()) {
        return Err(CgError::invalid(format!("{name} has a non-finite bound")));
    }
    if w.xmin > w.xmax || w.ymin > w.ymax {
        return Err(CgError::invalid(format!("{name} is inverted")));
    }
    Ok(())
}

fn validate_segment(p0: Point2, p1: Point2, w: Window) -> Result<()> {
    validate_point(p0, "p0")?;
    validate_point(p1, "p1")?;
    validate_window(w, "window")
}

/// The six Liang–Barsky differences must be finite, else `out_of_range`
/// (spec/clip.md#clip-domain). Within this domain no later intermediate overflows.
pub fn clip_domain(p0: Point2, p1: Point2, w: Window) -> Result<()> {
    // Both endpoints' distances to the edges, so the domain does not depend on direction.
    let diffs = [
        p1.x - p0.x,
        p1.y - p0.y,
        p0.x - w.xmin,
        w.xmax - p0.x,
        p0.y - w.ymin,
        w.ymax - p0.y,
        p1.x - w.xmin,
        w.xmax - p1.x,
        p1.y - w.ymin,
        w.ymax - p1.y,
    ];
    if diffs.iter().any(|v| v.is_infinite()) {
        return Err(CgError::out_of_range("a coordinate difference overflows binary64"));
    }
    Ok(())
}

// spec/clip.md#outcode-numbering

/// How `clip.outcode` numbers its bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Numbering {
    /// TOP = 8, BOTTOM = 4, RIGHT = 2, LEFT = 1.
    Spec,
    /// The slide's diagram: above 8, left 4, below 2, right 1.
    Lecture,
}

/// The spec's code in `numbering` (spec/clip.md#outcode-numbering).
pub fn renumber_outcode(code: u32, numbering: Numbering) -> u32 {
    match numbering {
        Numbering::Spec => code,
        Numbering::Lecture => {
            let bit = |b: u32, to: u32| if code & b != 0 { to } else { 0 };
            (code & TOP) | bit(BOTTOM, 2) | bit(RIGHT, 1) | bit(LEFT, 4)
        }
    }
}

// spec/clip.md#outcode

/// The outcode of a validated point. Strict comparisons: the border is inside.
fn region_code(p: Point2, w: Window) -> u32 {
    let mut code = 0;
    if p.y > w.ymax {
        code |= TOP;
    } else if p.y < w.ymin {
        code |= BOTTOM;
    }
    if p.x > w.xmax {
        code |= RIGHT;
    } else if p.x < w.xmin {
        code |= LEFT;
    }
    code
}

/// The Cohen–Sutherland outcode: TOP=8, BOTTOM=4, RIGHT=2, LEFT=1
/// (spec/clip.md#outcode).
pub fn outcode(p: Point2, w: Window) -> Result<u32> {
    validate_point(p, "point")?;
    validate_window(w, "window")?;
    Ok(region_code(p, w))
}

// spec/clip.md#cs-classify

/// The trivial accept/reject test, errata 1 and 4 corrected (spec/clip.md#cs-classify).
/// Only comparisons: no clip-domain check.
pub fn cs_classify(p0: Point2, p1: Point2, w: Window) -> Result<Classification> {
    validate_segment(p0, p1, w)?;
    let (c0, c1) = (region_code(p0, w), region_code(p1, w));
    Ok(if (c0 | c1) == 0 {
        Classification::Accept
    } else if (c0 & c1) != 0 {
        Classification::Reject
    } else {
        Classification::Clip
    })
}

// spec/clip.md#cohen-sutherland

/// One endpoint replacement of Cohen–Sutherland.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipStep {
    pub boundary: Boundary,
    pub endpoint: Endpoint,
    pub point: Point2,
}

/// `{accepted, p0, p1, steps}`; `p0`, `p1` are `None` when rejected
/// (spec/clip.md#cs-results).
#[derive(Clone, Debug, PartialEq)]
pub struct CohenSutherlandResult {
    pub accepted: bool,
    pub p0: Option<Point2>,
    pub p1: Option<Point2>,
    pub steps: Vec<ClipStep>,
}

/// The intersection of the segment with a boundary line, computed from the endpoint `r`
/// being replaced towards the other endpoint `o` (spec/clip.md#cs-intersect).
///
/// The denominator is never 0 (r is strictly outside, o is not); t is formed first so
/// it rounds into [0, 1]; the boundary coordinate is set exactly and the free one is
/// clamped into the span of r and o, which only undoes rounding.
pub fn cs_intersect(r: Point2, o: Point2, boundary: Boundary, w: Window) -> Point2 {
    match boundary {
        Boundary::Top | Boundary::Bottom => {
            let yb = if boundary == Boundary::Top { w.ymax } else { w.ymin };
            let t = (yb - r.y) / (o.y - r.y);
            let x = r.x + t * (o.x - r.x);
            Point2::new(clamp_between(x, r.x, o.x), yb)
        }
        Boundary::Left | Boundary::Right => {
            let xb = if boundary == Boundary::Left { w.xmin } else { w.xmax };
            let t = (xb - r.x) / (o.x - r.x);
            let y = r.y + t * (o.y - r.y);
            Point2::new(xb, clamp_between(y, r.y, o.y))
        }
    }
}

/// Cohen–Sutherland clipping, one boundary at a time in the order top, left, bottom,
/// right, the trivial test before each (spec/clip.md#cohen-sutherland).
pub fn cohen_sutherland(p0: Point2, p1: Point2, w: Window) -> Result<CohenSutherlandResult> {
    validate_segment(p0, p1, w)?;
    clip_domain(p0, p1, w)?;
    let (mut p0, mut p1) = (p0, p1);
    let mut steps = Vec::new();
    for boundary in CS_BOUNDARIES {
        let (c0, c1) = (region_code(p0, w), region_code(p1, w));
        if (c0 | c1) == 0 {
            return Ok(CohenSutherlandResult { accepted: true, p0: Some(p0), p1: Some(p1), steps });
        }
        if (c0 & c1) != 0 {
            return Ok(CohenSutherlandResult { accepted: false, p0: None, p1: None, steps });
        }
        // Without a trivial reject at most one endpoint is beyond this boundary.
        let bit = boundary.bit();
        if c0 & bit != 0 {
            p0 = cs_intersect(p0, p1, boundary, w);
            steps.push(ClipStep { boundary, endpoint: Endpoint::P0, point: p0 });
        } else if c1 & bit != 0 {
            p1 = cs_intersect(p1, p0, boundary, w);
            steps.push(ClipStep { boundary, endpoint: Endpoint::P1, point: p1 });
        }
    }
    // Both endpoints are inside now (spec/clip.md#cs-lemma).
    Ok(CohenSutherlandResult { accepted: true, p0: Some(p0), p1: Some(p1), steps })
}

// spec/clip.md#lb-pq

/// The four `[p, q]` pairs of `t*p <= q`, in the order left, right, bottom, top
/// (spec/clip.md#lb-pq). `-dx` is a negation, so it is `-0.0` when `x0 == x1`.
pub fn lb_pq(p0: Point2, p1: Point2, w: Window) -> Result<[[f64; 2]; 4]> {
    validate_segment(p0, p1, w)?;
    clip_domain(p0, p1, w)?;
    let dx = p1.x - p0.x;
    let dy = p1.y - p0.y;
    Ok([
        [-dx, p0.x - w.xmin], // left:   xmin <= x0 + t*dx
        [dx, w.xmax - p0.x],  // right:  x0 + t*dx <= xmax
        [-dy, p0.y - w.ymin], // bottom: ymin <= y0 + t*dy
        [dy, w.ymax - p0.y],  // top:    y0 + t*dy <= ymax
    ])
}

// spec/clip.md#lb-rule

/// `{action, t}`; `t = q/p` as computed, `None` when `p == 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LbRuleResult {
    pub action: LbAction,
    pub t: Option<f64>,
}

/// One boundary's rule against the current parameter interval `[t0, t1]`
/// (spec/clip.md#lb-rule); also the inner step of [`liang_barsky`].
pub fn lb_rule_step(p: f64, q: f64, t0: f64, t1: f64) -> LbRuleResult {
    let rule = |action, t| LbRuleResult { action, t };
    if p == 0.0 {
        // Parallel to the boundary: outside it, or inside (or on the edge).
        let action = if q < 0.0 { LbAction::Reject } else { LbAction::NoChange };
        return rule(action, None);
    }
    let t = q / p;
    if p < 0.0 {
        // Entering: a lower bound on t.
        if t > t1 {
            return rule(LbAction::Reject, Some(t));
        }
        if t > t0 {
            return rule(LbAction::ReplaceV0, Some(t));
        }
        rule(LbAction::NoChange, Some(t))
    } else {
        // Leaving: an upper bound on t.
        if t < t0 {
            return rule(LbAction::Reject, Some(t));
        }
        if t < t1 {
            return rule(LbAction::ReplaceV1, Some(t));
        }
        rule(LbAction::NoChange, Some(t))
    }
}

/// The lecture's rules table for one boundary with the segment still `[0, 1]`,
/// extended to t = 0, t = 1 and p = 0 (spec/clip.md#lb-rule).
pub fn lb_rule(p: f64, q: f64) -> Result<LbRuleResult> {
    if !(p.is_finite() && q.is_finite()) {
        return Err(CgError::invalid("p and q must be finite"));
    }
    let r = lb_rule_step(p, q, 0.0, 1.0);
    // A subnormal p can overflow q/p; an infinite t is never returned.
    if r.t.is_some_and(f64::is_infinite) {
        return Err(CgError::out_of_range("q/p overflows binary64"));
    }
    Ok(r)
}

// spec/clip.md#liang-barsky

/// `{accepted, t0, t1, t0_boundary, t1_boundary, p0, p1, reject_boundary}`
/// (spec/clip.md#lb-results).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiangBarskyResult {
    pub accepted: bool,
    pub t0: Option<f64>,
    pub t1: Option<f64>,
    pub t0_boundary: Option<Boundary>,
    pub t1_boundary: Option<Boundary>,
    pub p0: Option<Point2>,
    pub p1: Option<Point2>,
    pub reject_boundary: Option<Boundary>,
}

/// A clipped endpoint (spec/clip.md#lb-endpoint): set by a boundary, it gets that
/// boundary's coordinate exactly and `p0 + t*d` clamped into the window on the other
/// axis. Left unclipped, it is `original` clamped into the window: bit for bit when
/// inside (so `-0.0` survives), on the border when rounding (q/p exactly 0 or 1) let an
/// outside endpoint through.
pub fn lb_endpoint(
    original: Point2,
    boundary: Option<Boundary>,
    t: f64,
    p0: Point2,
    d: Point2,
    w: Window,
) -> Point2 {
    match boundary {
        None => Point2::new(clamp(original.x, w.xmin, w.xmax), clamp(original.y, w.ymin, w.ymax)),
        Some(Boundary::Left) => Point2::new(w.xmin, clamp(p0.y + t * d.y, w.ymin, w.ymax)),
        Some(Boundary::Right) => Point2::new(w.xmax, clamp(p0.y + t * d.y, w.ymin, w.ymax)),
        Some(Boundary::Bottom) => Point2::new(clamp(p0.x + t * d.x, w.xmin, w.xmax), w.ymin),
        Some(Boundary::Top) => Point2::new(clamp(p0.x + t * d.x, w.xmin, w.xmax), w.ymax),
    }
}

/// Liang–Barsky clipping; an accepted segment lies in the closed window exactly
/// (spec/clip.md#liang-barsky).
pub fn liang_barsky(p0: Point2, p1: Point2, w: Window) -> Result<LiangBarskyResult> {
    let pq = lb_pq(p0, p1, w)?; // validates and checks the clip domain
    let d = Point2::new(p1.x - p0.x, p1.y - p0.y);
    let (mut t0, mut t1) = (0.0, 1.0);
    let (mut b0, mut b1) = (None, None);
    for (boundary, [p, q]) in LB_BOUNDARIES.into_iter().zip(pq) {
        // An infinite t (subnormal p) is only compared here, never stored.
        let r = lb_rule_step(p, q, t0, t1);
        match (r.action, r.t) {
            (LbAction::Reject, _) => {
                return Ok(LiangBarskyResult {
                    accepted: false,
                    t0: None,
                    t1: None,
                    t0_boundary: None,
                    t1_boundary: None,
                    p0: None,
                    p1: None,
                    reject_boundary: Some(boundary),
                })
            }
            (LbAction::ReplaceV0, Some(t)) => (t0, b0) = (t, Some(boundary)),
            (LbAction::ReplaceV1, Some(t)) => (t1, b1) = (t, Some(boundary)),
            _ => {}
        }
    }
    Ok(LiangBarskyResult {
        accepted: true,
        t0: Some(t0),
        t1: Some(t1),
        t0_boundary: b0,
        t1_boundary: b1,
        p0: Some(lb_endpoint(p0, b0, t0, p0, d, w)),
        p1: Some(lb_endpoint(p1, b1, t1, p0, d, w)),
        reject_boundary: None,
    })
}

// spec/clip.md#window-to-viewport

/// The affine map of `w` onto `v`, [FvD] §5.4 (spec/clip.md#window-to-viewport).
/// `(p.x - w.xmin)` comes first, so `w.xmin` maps to `v.xmin` exactly.
pub fn window_to_viewport(p: Point2, w: Window, v: Window) -> Result<Point2> {
    validate_point(p, "point")?;
    validate_window(w, "window")?;
    validate_window(v, "viewport")?;
    let (ww, wh) = (w.xmax - w.xmin, w.ymax - w.ymin);
    let (vw, vh) = (v.xmax - v.xmin, v.ymax - v.ymin);
    if [ww, wh, vw, vh].iter().any(|s| s.is_infinite()) {
        return Err(CgError::out_of_range("a window or viewport extent overflows binary64"));
    }
    if ww == 0.0 || wh == 0.0 {
        return Err(CgError::degenerate("the window has zero width or height"));
    }
    let (sx, sy) = (vw / ww, vh / wh);
    let (ex, ey) = (p.x - w.xmin, p.y - w.ymin);
    let (mx, my) = (ex * sx, ey * sy);
    let (x, y) = (mx + v.xmin, my + v.ymin);
    if ![sx, sy, ex, ey, mx, my, x, y].iter().all(|s| s.is_finite()) {
        return Err(CgError::out_of_range("the mapped point overflows binary64"));
    }
    Ok(Point2::new(x, y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::errors::ErrorCode;

    /// The window of most cases: [0, 10] x [0, 10].
    const W: Window = Window::new(0.0, 0.0, 10.0, 10.0);

    fn pt(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    /// Bitwise equality, so that -0.0 != 0.0.
    fn same(a: Point2, b: Point2) -> bool {
        a.x.to_bits() == b.x.to_bits() && a.y.to_bits() == b.y.to_bits()
    }

    fn assert_point(got: Option<Point2>, want: Point2) {
        let got = got.expect("a point");
        assert!(same(got, want), "got {got:?}, want {want:?}");
    }

    #[test]
    fn outcode_nine_regions_and_border() {
        // Strict comparisons: (5, 10) on the top edge has no TOP bit.
        #[rustfmt::skip]
        let cases = [
            ((-1.0, 11.0), 9), ((5.0, 11.0), 8), ((11.0, 11.0), 10),
            ((-1.0, 5.0), 1),  ((5.0, 5.0), 0),  ((11.0, 5.0), 2),
            ((-1.0, -1.0), 5), ((5.0, -1.0), 4), ((11.0, -1.0), 6),
            ((5.0, 10.0), 0), ((0.0, 0.0), 0), ((-0.0, -0.0), 0), ((10.0, 10.0), 0),
        ];
        for ((x, y), want) in cases {
            assert_eq!(outcode(pt(x, y), W), Ok(want), "({x}, {y})");
        }
    }

    #[test]
    fn validation_errors() {
        let inv = ErrorCode::InvalidArgument;
        assert_eq!(outcode(pt(f64::NAN, 0.0), W).unwrap_err().code, inv);
        assert_eq!(outcode(pt(0.0, f64::INFINITY), W).unwrap_err().code, inv);
        // Inverted window: xmin > xmax.
        assert_eq!(outcode(pt(0.0, 0.0), Window::new(1.0, 0.0, 0.0, 1.0)).unwrap_err().code, inv);
        // A zero-width window is valid: (0, 5) is on it, (1, 5) right of it.
        let seg = Window::new(0.0, 0.0, 0.0, 10.0);
        assert_eq!(outcode(pt(0.0, 5.0), seg), Ok(0));
        assert_eq!(outcode(pt(1.0, 5.0), seg), Ok(RIGHT));
    }

    #[test]
    fn cs_classify_trivial_tests() {
        // Both inside: 0 | 0 == 0.
        assert_eq!(cs_classify(pt(1.0, 1.0), pt(2.0, 2.0), W), Ok(Classification::Accept));
        // Both left: 1 & 1 != 0.
        assert_eq!(cs_classify(pt(-1.0, -1.0), pt(-2.0, 5.0), W), Ok(Classification::Reject));
        // Left and right: 1 & 2 == 0.
        assert_eq!(cs_classify(pt(-5.0, 5.0), pt(15.0, 5.0), W), Ok(Classification::Clip));
        // Only comparisons, so a span beyond the largest double is fine here.
        assert_eq!(cs_classify(pt(-1.7e308, 0.0), pt(1.7e308, 0.0), W), Ok(Classification::Clip));
    }

    #[test]
    fn cs_horizontal_crossing() {
        // (-5,5)->(15,5): top: no TOP bit. left: p0 LEFT, t = (0 - -5)/(15 - -5) = 0.25,
        // y = 5 + 0.25*(5-5) = 5 -> p0 = (0,5). bottom: nothing. right: p1 RIGHT,
        // t = (10-15)/(0-15) = 1/3, y = 5 + t*0 = 5 -> p1 = (10,5). Loop ends: accepted.
        let r = cohen_sutherland(pt(-5.0, 5.0), pt(15.0, 5.0), W).unwrap();
        assert!(r.accepted);
        assert_point(r.p0, pt(0.0, 5.0));
        assert_point(r.p1, pt(10.0, 5.0));
        let steps: Vec<_> = r.steps.iter().map(|s| (s.boundary, s.endpoint)).collect();
        assert_eq!(steps, [(Boundary::Left, Endpoint::P0), (Boundary::Right, Endpoint::P1)]);
    }

    #[test]
    fn cs_top_step_then_accept() {
        // (2,12)->(6,4): top: p0 TOP, t = (10-12)/(4-12) = 0.25, x = 2 + 0.25*4 = 3
        // -> p0 = (3,10). left: both codes 0 -> accepted with one step.
        let r = cohen_sutherland(pt(2.0, 12.0), pt(6.0, 4.0), W).unwrap();
        assert!(r.accepted);
        assert_point(r.p0, pt(3.0, 10.0));
        assert_point(r.p1, pt(6.0, 4.0));
        assert_eq!(r.steps.len(), 1);
        assert_eq!((r.steps[0].boundary, r.steps[0].endpoint), (Boundary::Top, Endpoint::P0));
        assert!(same(r.steps[0].point, pt(3.0, 10.0)));
    }

    #[test]
    fn cs_rejected_after_a_step() {
        // (-2,9)->(3,14), the line y = x + 11 passes above the corner (0,10).
        // Codes 1 and 8: clip. top: p1 TOP, r = (3,14), o = (-2,9):
        // t = (10-14)/(9-14) = 0.8, x = 3 + 0.8*(-5) = 3 - 4 = -1 (0.8*5 rounds to 4)
        // -> p1 = (-1,10). left: codes 1 and 1 -> rejected, the step kept.
        let r = cohen_sutherland(pt(-2.0, 9.0), pt(3.0, 14.0), W).unwrap();
        assert!(!r.accepted);
        assert_eq!((r.p0, r.p1), (None, None));
        assert_eq!(r.steps.len(), 1);
        assert_eq!((r.steps[0].boundary, r.steps[0].endpoint), (Boundary::Top, Endpoint::P1));
        assert!(same(r.steps[0].point, pt(-1.0, 10.0)));
    }

    #[test]
    fn cs_corner_touch() {
        // (-1,9)->(1,11), y = x + 10 through the corner (0,10). top: p1 TOP,
        // t = (10-11)/(9-11) = 0.5, x = 1 + 0.5*(-2) = 0 -> p1 = (0,10). left: p0 LEFT,
        // r = (-1,9), o = (0,10): t = 1/1 = 1, y = 9 + 1*1 = 10, clamp into [9,10] -> 10
        // -> p0 = (0,10). bottom: both 0 -> accepted, one point.
        let r = cohen_sutherland(pt(-1.0, 9.0), pt(1.0, 11.0), W).unwrap();
        assert!(r.accepted);
        assert_point(r.p0, pt(0.0, 10.0));
        assert_point(r.p1, pt(0.0, 10.0));
        assert_eq!(r.steps.len(), 2);
    }

    #[test]
    fn unclipped_endpoints_keep_their_bits() {
        // (-0.0,5)->(5,5) is inside: CS accepts at once with the input as is.
        let r = cohen_sutherland(pt(-0.0, 5.0), pt(5.0, 5.0), W).unwrap();
        assert!(r.accepted && r.steps.is_empty());
        assert_point(r.p0, pt(-0.0, 5.0));
        // LB: dx = 5 - -0 = 5. left: p = -5, q = -0.0 - 0 = -0.0, t = -0.0/-5 = 0.0,
        // not > 0: no change. right: t = 10/5 = 2: no change. bottom/top: p = -0.0/0.0,
        // q = 5: no change. So p0 is the input (-0.0, 5) (clamp(-0.0, 0, 10) is v itself),
        // never x0 + 0*dx = 0.0.
        let r = liang_barsky(pt(-0.0, 5.0), pt(5.0, 5.0), W).unwrap();
        assert!(r.accepted);
        assert_eq!((r.t0_boundary, r.t1_boundary), (None, None));
        assert_point(r.p0, pt(-0.0, 5.0));
        assert_point(r.p1, pt(5.0, 5.0));
    }

    #[test]
    fn lb_pq_negates_dx() {
        // (3,1)->(3,4): dx = 0.0, dy = 3. left [-0.0, 3-0], right [0.0, 10-3],
        // bottom [-3, 1-0], top [3, 10-1].
        let pq = lb_pq(pt(3.0, 1.0), pt(3.0, 4.0), W).unwrap();
        assert_eq!(pq, [[0.0, 3.0], [0.0, 7.0], [-3.0, 1.0], [3.0, 9.0]]);
        assert!(pq[0][0].is_sign_negative() && pq[1][0].is_sign_positive());
    }

    #[test]
    fn lb_rule_table() {
        use LbAction::*;
        let cases = [
            // (p, q) -> (action, t): t = q/p.
            ((-2.0, -3.0), (Reject, Some(1.5))), // entering, t > 1
            ((-1.0, -0.5), (ReplaceV0, Some(0.5))), // entering, 0 < t < 1
            ((-1.0, -1.0), (ReplaceV0, Some(1.0))), // entering, t = 1: a touch
            ((-1.0, 1.0), (NoChange, Some(-1.0))), // entering, t < 0
            ((2.0, -1.0), (Reject, Some(-0.5))), // leaving, t < 0
            ((1.0, 0.0), (ReplaceV1, Some(0.0))), // leaving, t = 0: a touch
            ((4.0, 1.0), (ReplaceV1, Some(0.25))), // leaving, 0 < t < 1
            ((1.0, 1.0), (NoChange, Some(1.0))), // leaving, t = 1
            ((0.0, -1.0), (Reject, None)),       // parallel, outside
            ((0.0, 0.0), (NoChange, None)),      // parallel, on the edge
            ((-0.0, 3.0), (NoChange, None)),     // -0.0 == 0: parallel, inside
        ];
        for ((p, q), (action, t)) in cases {
            assert_eq!(lb_rule(p, q), Ok(LbRuleResult { action, t }), "p={p} q={q}");
        }
        // q = 0, p < 0: t = 0/-1 = -0.0, equal to 0, so no change, and t keeps its sign.
        let r = lb_rule(-1.0, 0.0).unwrap();
        assert_eq!(r.action, NoChange);
        assert_eq!(r.t.unwrap().to_bits(), (-0.0f64).to_bits());
        // 1/5e-324 overflows; NaN is not allowed.
        assert_eq!(lb_rule(5e-324, 1.0).unwrap_err().code, ErrorCode::OutOfRange);
        assert_eq!(lb_rule(f64::NAN, 1.0).unwrap_err().code, ErrorCode::InvalidArgument);
    }

    #[test]
    fn lb_horizontal_crossing() {
        // (-5,5)->(15,5): dx = 20, dy = 0. left [-20, -5]: t = 0.25 > 0 -> t0 = 0.25.
        // right [20, 15]: t = 0.75 < 1 -> t1 = 0.75. bottom [-0.0, 5], top [0, 5]:
        // parallel, inside. p0 = (0, clamp(5 + 0.25*0)) = (0,5), p1 = (10,5).
        let r = liang_barsky(pt(-5.0, 5.0), pt(15.0, 5.0), W).unwrap();
        assert!(r.accepted);
        assert_eq!((r.t0, r.t1), (Some(0.25), Some(0.75)));
        assert_eq!((r.t0_boundary, r.t1_boundary), (Some(Boundary::Left), Some(Boundary::Right)));
        assert_point(r.p0, pt(0.0, 5.0));
        assert_point(r.p1, pt(10.0, 5.0));
        assert_eq!(r.reject_boundary, None);
    }

    #[test]
    fn lb_along_the_top_edge() {
        // (-5,10)->(15,10): left/right as above; bottom [-0.0, 10], top [0.0, 0]:
        // p = 0 and q = 0 >= 0 -> no change. Accepted: (0,10)->(10,10).
        let r = liang_barsky(pt(-5.0, 10.0), pt(15.0, 10.0), W).unwrap();
        assert!(r.accepted);
        assert_point(r.p0, pt(0.0, 10.0));
        assert_point(r.p1, pt(10.0, 10.0));
    }

    #[test]
    fn lb_corner_touch() {
        // (-1,9)->(1,11): dx = dy = 2. left [-2, -1]: t = 0.5 -> t0 = 0.5 (left).
        // right [2, 11]: t = 5.5 -> no change. bottom [-2, 9]: t = -4.5 -> no change.
        // top [2, 1]: t = 0.5, not < t0, < t1 -> t1 = 0.5 (top).
        // p0 = (0, clamp(9 + 0.5*2)) = (0,10); p1 = (clamp(-1 + 0.5*2), 10) = (0.0,10).
        let r = liang_barsky(pt(-1.0, 9.0), pt(1.0, 11.0), W).unwrap();
        assert!(r.accepted);
        assert_eq!((r.t0, r.t1), (Some(0.5), Some(0.5)));
        assert_eq!((r.t0_boundary, r.t1_boundary), (Some(Boundary::Left), Some(Boundary::Top)));
        assert_point(r.p0, pt(0.0, 10.0));
        assert_point(r.p1, pt(0.0, 10.0));
    }

    #[test]
    fn lb_rejections() {
        // (-2,9)->(3,14): left [-5, -2]: t0 = 0.4. right [5, 12]: t = 2.4, no change.
        // bottom [-5, 9]: t = -1.8, no change. top [5, 1]: t = 0.2 < t0 -> reject (top).
        let r = liang_barsky(pt(-2.0, 9.0), pt(3.0, 14.0), W).unwrap();
        assert!(!r.accepted);
        assert_eq!(r.reject_boundary, Some(Boundary::Top));
        assert_eq!((r.t0, r.t1, r.p0, r.p1), (None, None, None, None));
        // Zero length at (11,5): left [-0.0, 11] no change; right [0.0, 10-11 = -1]:
        // parallel and outside -> reject (right).
        let r = liang_barsky(pt(11.0, 5.0), pt(11.0, 5.0), W).unwrap();
        assert_eq!((r.accepted, r.reject_boundary), (false, Some(Boundary::Right)));
        // Zero length on the border (10,10): every p = ±0, every q >= 0 -> accepted as is.
        let r = liang_barsky(pt(10.0, 10.0), pt(10.0, 10.0), W).unwrap();
        assert!(r.accepted);
        assert_point(r.p0, pt(10.0, 10.0));
    }

    #[test]
    fn lb_clamps_an_unclipped_endpoint_that_rounding_left_outside() {
        // (-1e17,5)->(15,5): right: p = fl(15 + 1e17) = 1e17, q = fl(10 + 1e17) = 1e17,
        // t = 1: no change, though p1 is 5 outside; the clamp gives (10,5), the exact end.
        let r = liang_barsky(pt(-1e17, 5.0), pt(15.0, 5.0), W).unwrap();
        assert!(r.accepted);
        assert_eq!((r.t1, r.t1_boundary), (Some(1.0), None));
        assert_point(r.p1, pt(10.0, 5.0));
        // (-5e-324,5)->(-20,5): dx = fl(-20 + 5e-324) = -20. left: p = 20, q = -5e-324,
        // t = fl(-5e-324/20) = -0.0: not < t0 = 0, < t1 = 1, so t1 = -0.0 (left), a
        // knife-edge accept. right: t = 10/-20 = -0.5: no change. p0 (unclipped) clamps
        // from (-5e-324,5) to (0,5); p1 = (0, clamp(5 + -0.0*0)) = (0,5).
        let r = liang_barsky(pt(-5e-324, 5.0), pt(-20.0, 5.0), W).unwrap();
        assert!(r.accepted);
        assert_eq!(r.t1_boundary, Some(Boundary::Left));
        assert_eq!(r.t1.unwrap().to_bits(), (-0.0f64).to_bits());
        assert_point(r.p0, pt(0.0, 5.0));
        assert_point(r.p1, pt(0.0, 5.0));
    }

    #[test]
    fn clip_domain_overflow() {
        // x1 - x0 = 1.7e308 - -1.7e308 = 3.4e308 > DBL_MAX: infinite.
        let (a, b) = (pt(-1.7e308, 0.0), pt(1.7e308, 0.0));
        assert_eq!(cohen_sutherland(a, b, W).unwrap_err().code, ErrorCode::OutOfRange);
        assert_eq!(lb_pq(a, b, W).unwrap_err().code, ErrorCode::OutOfRange);
        assert_eq!(liang_barsky(a, b, W).unwrap_err().code, ErrorCode::OutOfRange);
        // Validation comes first: NaN p1 with the same p0 is invalid_argument.
        let nan = pt(f64::NAN, 0.0);
        assert_eq!(liang_barsky(a, nan, W).unwrap_err().code, ErrorCode::InvalidArgument);
    }

    #[test]
    fn window_to_viewport_map() {
        // (5,5) from [0,10]^2 to [100,200]x[0,50]: sx = 100/10 = 10, sy = 50/10 = 5;
        // x = (5-0)*10 + 100 = 150, y = (5-0)*5 + 0 = 25.
        let v = Window::new(100.0, 0.0, 200.0, 50.0);
        assert_eq!(window_to_viewport(pt(5.0, 5.0), W, v), Ok(pt(150.0, 25.0)));
        // w.xmin maps to v.xmin = -0.0 as (0-0)*sx + -0.0 = 0.0 + -0.0 = +0.0.
        let v = Window::new(-0.0, -0.0, 1.0, 1.0);
        let got = window_to_viewport(pt(0.0, 0.0), W, v).unwrap();
        assert!(same(got, pt(0.0, 0.0)));
        // Zero-width window: degenerate. Inverted viewport: invalid_argument.
        let thin = Window::new(0.0, 0.0, 0.0, 10.0);
        assert_eq!(
            window_to_viewport(pt(0.0, 0.0), thin, W).unwrap_err().code,
            ErrorCode::Degenerate
        );
        let inv = Window::new(0.0, 1.0, 1.0, 0.0);
        assert_eq!(
            window_to_viewport(pt(0.0, 0.0), W, inv).unwrap_err().code,
            ErrorCode::InvalidArgument
        );
        // An extent that overflows: ww = 1.7e308 - -1.7e308 = inf.
        let huge = Window::new(-1.7e308, 0.0, 1.7e308, 1.0);
        assert_eq!(
            window_to_viewport(pt(0.0, 0.0), huge, W).unwrap_err().code,
            ErrorCode::OutOfRange
        );
        // A finite point far outside: (1e308 - 0) * (1e10/10) overflows.
        let big = Window::new(0.0, 0.0, 1e10, 1e10);
        assert_eq!(
            window_to_viewport(pt(1e308, 0.0), W, big).unwrap_err().code,
            ErrorCode::OutOfRange
        );
    }
}
