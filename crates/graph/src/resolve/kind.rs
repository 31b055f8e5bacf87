//! What a pass records, evaluated and checked: dispatch sizes and indirect arguments, draw
//! counts, copies of whole resources and of texture rectangles.

use super::context::PassContext;
use super::geometry::draw_pass;
use super::uses::DeclaredView;
use crate::counts::count32;
use crate::flat::{DispatchDef, ExprAt, NameRef, PassDef, PassKindDef};
use crate::formats::format_name;
use crate::params::eval;
use crate::plan::{Access, Dispatch, Location, PassKind, Rect, ResourceDesc, ResourceId, Use};
use crate::rects::{eval_rect, outside};

impl PassContext<'_> {
    /// The pass's kind with its counts evaluated (zeros for a disabled pass); copy and
    /// indirect accesses are added to `uses`.
    pub(crate) fn kind(
        &mut self,
        p: &PassDef,
        uses: &mut Vec<Use>,
        enabled: bool,
        ok: &mut bool,
    ) -> Option<PassKind> {
        let pass = p.name.value.clone();
        let num = |this: &mut Self, e: &ExprAt, what: &str, min: f64| {
            if !enabled {
                return Some(0);
            }
            match count32(e, this.params, &format!("{what} of pass `{pass}`"), min) {
                Ok(v) => Some(v),
                Err(err) => {
                    this.errors.push(err);
                    None
                }
            }
        };
        match &p.kind {
            PassKindDef::Compute(d) => {
                let dispatch = match d {
                    DispatchDef::Groups(xyz) | DispatchDef::Threads(xyz) => {
                        let x = num(self, &xyz[0], "dispatch x", 1.0);
                        let y = num(self, &xyz[1], "dispatch y", 1.0);
                        let z = num(self, &xyz[2], "dispatch z", 1.0);
                        let v = [x?, y?, z?];
                        if enabled {
                            self.check_groups(d, xyz, v);
                        }
                        if matches!(d, DispatchDef::Groups(_)) {
                            Dispatch::Groups(v)
                        } else {
                            Dispatch::Threads(v)
                        }
                    }
                    DispatchDef::Indirect(buffer, offset) => {
                        let off = num(self, offset, "indirect offset", 0.0);
                        *ok &= self.push_use(
                            uses,
                            buffer,
                            Access::Indirect,
                            DeclaredView::None,
                            &p.name.value,
                        );
                        let id = self.index.get(&buffer.full).copied()?;
                        let off = u64::from(off?);
                        self.check_indirect(id, off, offset, enabled);
                        Dispatch::Indirect {
                            buffer: id,
                            offset: off,
                        }
                    }
                };
                Some(PassKind::Compute(dispatch))
            }
            PassKindDef::Fullscreen => Some(PassKind::Fullscreen),
            PassKindDef::Render {
                vertices,
                instances,
                ..
            } => {
                let v = num(self, vertices, "vertex count", 1.0);
                let i = num(self, instances, "instance count", 1.0);
                Some(PassKind::Render {
                    vertices: v?,
                    instances: i?,
                })
            }
            PassKindDef::Draw(draw) => {
                let Some(index) = self
                    .geometry
                    .iter()
                    .position(|g| g.name == draw.geometry.value)
                else {
                    if self.failed_geometry.contains(&draw.geometry.value) {
                        return None;
                    }
                    let known: Vec<&str> = self.geometry.iter().map(|g| g.name.as_str()).collect();
                    self.err(
                        &draw.geometry.location,
                        format!(
                            "pass `{pass}` draws unknown geometry `{}` (declared: {})",
                            draw.geometry.value,
                            if known.is_empty() {
                                "none".to_owned()
                            } else {
                                known.join(", ")
                            }
                        ),
                    );
                    return None;
                };
                let bias = if enabled {
                    self.bias(&draw.depth_bias, &draw.slope_bias, &pass)?
                } else {
                    (0, 0.0)
                };
                Some(PassKind::Draw(Box::new(draw_pass(
                    draw, index, bias.0, bias.1,
                ))))
            }
            PassKindDef::Copy { from, to, region } => {
                *ok &= self.push_use(
                    uses,
                    from,
                    Access::CopySrc,
                    DeclaredView::None,
                    &p.name.value,
                );
                let dst = match region {
                    Some(_) => Access::CopyDstRegion,
                    None => Access::CopyDst,
                };
                *ok &= self.push_use(uses, to, dst, DeclaredView::None, &p.name.value);
                let (from_id, to_id) = (
                    self.index.get(&from.full).copied()?,
                    self.index.get(&to.full).copied()?,
                );
                let region = match (region, enabled) {
                    (Some(r), true) => {
                        let what = format!("region of pass `{pass}`");
                        match eval_rect(r, self.params, &what) {
                            Ok(rect) => Some((rect, r.location.clone())),
                            Err(errors) => {
                                self.errors.extend(errors);
                                return None;
                            }
                        }
                    }
                    _ => None,
                };
                match &region {
                    Some((rect, at)) => self.check_copy_region(from_id, to_id, *rect, at),
                    None => self.check_copy(from_id, to_id, to),
                }
                Some(PassKind::Copy {
                    from: from_id,
                    to: to_id,
                    region: region.map(|(rect, _)| rect),
                })
            }
        }
    }

    /// A `Draw` pass's constant bias (a whole number in i32) and slope bias (finite in f32).
    fn bias(&mut self, depth: &ExprAt, slope: &ExprAt, pass: &str) -> Option<(i32, f32)> {
        let value = |this: &mut Self, e: &ExprAt| match eval(e, this.params) {
            Ok(v) => Some(v),
            Err(err) => {
                this.errors.push(err);
                None
            }
        };
        let d = value(self, depth);
        let s = value(self, slope);
        let (d, s) = (d?, s?);
        let mut ok = true;
        if d.fract() != 0.0 || d.abs() > f64::from(i32::MAX) {
            self.err(
                &depth.location,
                format!(
                    "depth_bias `{}` of pass `{pass}` gives {d}: must be a whole number within i32",
                    depth.text
                ),
            );
            ok = false;
        }
        if !s.is_finite() || s.abs() > f64::from(f32::MAX) {
            self.err(
                &slope.location,
                format!(
                    "slope_bias `{}` of pass `{pass}` gives {s}: must be a finite f32",
                    slope.text
                ),
            );
            ok = false;
        }
        ok.then_some((d as i32, s as f32))
    }

    /// Workgroups along each dimension within the device's limit; a thread count needs at
    /// least its count over the largest workgroup the device allows.
    fn check_groups(&mut self, d: &DispatchDef, xyz: &[ExprAt; 3], v: [u32; 3]) {
        let max = self.limits.max_compute_workgroups_per_dimension;
        let threads = matches!(d, DispatchDef::Threads(_));
        for (i, (axis, e)) in ["x", "y", "z"].iter().zip(xyz).enumerate() {
            let count = v[i];
            let size = self.limits.max_compute_workgroup_size[i].max(1);
            let groups = if threads { count.div_ceil(size) } else { count };
            if groups <= max {
                continue;
            }
            let m = if threads {
                format!(
                    "dispatch {axis} `{}` gives {count} threads: at least {groups} workgroups of at most \
                     {size} (max_compute_workgroup_size_{axis}), over the device's \
                     max_compute_workgroups_per_dimension {max}",
                    e.text
                )
            } else {
                format!(
                    "dispatch {axis} `{}` gives {count} workgroups: over the device's \
                     max_compute_workgroups_per_dimension {max}",
                    e.text
                )
            };
            self.err(&e.location, m);
        }
    }

    fn check_indirect(&mut self, id: ResourceId, offset: u64, at: &ExprAt, enabled: bool) {
        let r = &self.resources[id.0 as usize];
        if !enabled || !matches!(r.desc, ResourceDesc::Buffer(_)) {
            return;
        }
        if !offset.is_multiple_of(4) || offset + 12 > r.bytes {
            self.err(
                &at.location,
                format!(
                    "indirect offset {offset} into `{}` ({} bytes): expected a multiple of 4 with \
                     12 bytes of arguments after it",
                    r.name, r.bytes
                ),
            );
        }
    }

    fn check_copy(&mut self, from: ResourceId, to: ResourceId, at: &NameRef) {
        let (a, b) = (
            &self.resources[from.0 as usize],
            &self.resources[to.0 as usize],
        );
        let problem = match (&a.desc, &b.desc) {
            (ResourceDesc::Texture(x), ResourceDesc::Texture(y)) => {
                (x.format != y.format || x.size != y.size || x.dimension != y.dimension).then(|| {
                    format!(
                        "copy from `{}` ({} {:?}) to `{}` ({} {:?}): expected the same format and extent",
                        a.name,
                        format_name(x.format),
                        x.size,
                        b.name,
                        format_name(y.format),
                        y.size
                    )
                })
            }
            (ResourceDesc::Buffer(_), ResourceDesc::Buffer(_)) => (b.bytes < a.bytes).then(|| {
                format!(
                    "copy from `{}` ({} bytes) to `{}` ({} bytes): the destination is smaller",
                    a.name, a.bytes, b.name, b.bytes
                )
            }),
            _ => Some(format!(
                "copy from `{}` to `{}`: expected two textures or two buffers",
                a.name, b.name
            )),
        };
        if let Some(m) = problem {
            self.err(&at.location, m);
        }
    }

    /// A rectangle copy: two textures of one format, the rectangle inside both.
    fn check_copy_region(&mut self, from: ResourceId, to: ResourceId, rect: Rect, at: &Location) {
        let (a, b) = (
            &self.resources[from.0 as usize],
            &self.resources[to.0 as usize],
        );
        let (ResourceDesc::Texture(x), ResourceDesc::Texture(y)) = (&a.desc, &b.desc) else {
            let m = format!(
                "copy from `{}` to `{}`: a region copies between textures; buffers copy whole",
                a.name, b.name
            );
            return self.err(at, m);
        };
        let mut problems = Vec::new();
        if x.format != y.format {
            problems.push(format!(
                "copy from `{}` ({}) to `{}` ({}): expected the same format",
                a.name,
                format_name(x.format),
                b.name,
                format_name(y.format)
            ));
        }
        for (name, t) in [(&a.name, x), (&b.name, y)] {
            if let Some(why) = outside(rect, [t.size[0], t.size[1]]) {
                problems.push(format!("copy region on `{name}`: {why}"));
            }
        }
        for m in problems {
            self.err(at, m);
        }
    }
}
