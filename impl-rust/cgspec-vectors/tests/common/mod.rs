//! Two "student" outcode functions: the reference's, through its library, and one with the
//! LEFT and RIGHT bits swapped.
use cgspec_vectors::{number, Json, SpecError};

fn point(v: &Json) -> Result<cgref::clip::Point2, SpecError> {
    match v.as_array() {
        Some(a) if a.len() == 2 => Ok(cgref::clip::Point2 { x: number(&a[0])?, y: number(&a[1])? }),
        _ => Err(SpecError::new("invalid_argument", "point: two numbers")),
    }
}

fn window(v: &Json) -> Result<cgref::clip::Window, SpecError> {
    let field =
        |k: &str| v.get(k).ok_or_else(|| SpecError::new("invalid_argument", k)).and_then(number);
    if !v.is_object() {
        return Err(SpecError::new("invalid_argument", "window: an object"));
    }
    Ok(cgref::clip::Window {
        xmin: field("xmin")?,
        ymin: field("ymin")?,
        xmax: field("xmax")?,
        ymax: field("ymax")?,
    })
}

pub fn outcode_right(args: &Json) -> Result<Json, SpecError> {
    let (p, w) = (point(&args["point"])?, window(&args["window"])?);
    // `numbering` is optional (spec/clip.md#outcode-numbering)
    let numbering = match args.get("numbering").map(|v| v.as_str()) {
        None => cgref::clip::Numbering::Spec,
        Some(Some("spec")) => cgref::clip::Numbering::Spec,
        Some(Some("lecture")) => cgref::clip::Numbering::Lecture,
        Some(_) => return Err(SpecError::new("invalid_argument", "numbering: spec or lecture")),
    };
    cgref::clip::outcode(p, w)
        .map(|c| Json::from(cgref::clip::renumber_outcode(c, numbering)))
        .map_err(|e| SpecError {
            code: e.code.as_str().into(),
            message: e.message,
            detail: e.detail,
        })
}

pub fn outcode_wrong(args: &Json) -> Result<Json, SpecError> {
    let (p, w) = (point(&args["point"])?, window(&args["window"])?);
    let mut code = 0;
    if p.y > w.ymax {
        code |= 8
    }
    if p.y < w.ymin {
        code |= 4
    }
    if p.x > w.xmax {
        code |= 1
    } // the bug: RIGHT is 2
    if p.x < w.xmin {
        code |= 2
    } // and LEFT is 1
    Ok(Json::from(code))
}
