//! Protocol bindings of the clip ops (spec/ops/clip.json).

use super::codec::{enum_to_json, number, object, optional_enumeration, point, window, ToJson};
use super::OpTable;
use cgref::clip::{
    self, Boundary, Classification, ClipStep, CohenSutherlandResult, Endpoint, LbAction,
    LbRuleResult, LiangBarskyResult,
};
use serde_json::Value;

pub fn register(table: &mut OpTable) {
    table.insert("clip.outcode", |a| {
        let code = clip::outcode(point(a, "point")?, window(a, "window")?)?;
        // `numbering` is optional, checked after point and window (spec/clip.md#outcode-numbering).
        let numbering = match optional_enumeration(a, "numbering", &["spec", "lecture"], "spec")? {
            "lecture" => clip::Numbering::Lecture,
            _ => clip::Numbering::Spec,
        };
        Ok(clip::renumber_outcode(code, numbering).to_json())
    });
    table.insert("clip.cs_classify", |a| {
        Ok(clip::cs_classify(point(a, "p0")?, point(a, "p1")?, window(a, "window")?)?.to_json())
    });
    table.insert("clip.cohen_sutherland", |a| {
        Ok(clip::cohen_sutherland(point(a, "p0")?, point(a, "p1")?, window(a, "window")?)?
            .to_json())
    });
    table.insert("clip.lb_pq", |a| {
        Ok(clip::lb_pq(point(a, "p0")?, point(a, "p1")?, window(a, "window")?)?.to_json())
    });
    table
        .insert("clip.lb_rule", |a| Ok(clip::lb_rule(number(a, "p")?, number(a, "q")?)?.to_json()));
    table.insert("clip.liang_barsky", |a| {
        Ok(clip::liang_barsky(point(a, "p0")?, point(a, "p1")?, window(a, "window")?)?.to_json())
    });
    table.insert("clip.window_to_viewport", |a| {
        let (p, w, v) = (point(a, "point")?, window(a, "window")?, window(a, "viewport")?);
        Ok(clip::window_to_viewport(p, w, v)?.to_json())
    });
}

enum_to_json!(Boundary, Endpoint, Classification, LbAction);

impl ToJson for ClipStep {
    fn to_json(&self) -> Value {
        object([
            ("boundary", self.boundary.to_json()),
            ("endpoint", self.endpoint.to_json()),
            ("point", self.point.to_json()),
        ])
    }
}

impl ToJson for CohenSutherlandResult {
    fn to_json(&self) -> Value {
        object([
            ("accepted", self.accepted.to_json()),
            ("p0", self.p0.to_json()),
            ("p1", self.p1.to_json()),
            ("steps", self.steps.to_json()),
        ])
    }
}

impl ToJson for LbRuleResult {
    fn to_json(&self) -> Value {
        object([("action", self.action.to_json()), ("t", self.t.to_json())])
    }
}

impl ToJson for LiangBarskyResult {
    fn to_json(&self) -> Value {
        object([
            ("accepted", self.accepted.to_json()),
            ("t0", self.t0.to_json()),
            ("t1", self.t1.to_json()),
            ("t0_boundary", self.t0_boundary.to_json()),
            ("t1_boundary", self.t1_boundary.to_json()),
            ("p0", self.p0.to_json()),
            ("p1", self.p1.to_json()),
            ("reject_boundary", self.reject_boundary.to_json()),
        ])
    }
}
