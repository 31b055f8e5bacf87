//! Every expression of a flattened description, for rewriting the names it reads: parameter
//! defaults, texture extents, buffer sizes and everything a pass evaluates.

use crate::flat::{DispatchDef, ExprAt, GraphDesc, PassDef, PassKindDef, RectDef};

/// Calls `f` on every expression of `desc`.
pub(super) fn each_expr(desc: &mut GraphDesc, f: &mut dyn FnMut(&mut ExprAt)) {
    for def in desc.params.values_mut() {
        f(&mut def.value);
    }
    for t in &mut desc.textures {
        let e = &mut t.extent;
        for x in [
            &mut e.width,
            &mut e.height,
            &mut e.depth,
            &mut e.layers,
            &mut e.mips,
        ] {
            f(x);
        }
    }
    for b in &mut desc.buffers {
        f(&mut b.size);
    }
    for p in &mut desc.passes {
        pass_exprs(p, f);
    }
}

fn pass_exprs(p: &mut PassDef, f: &mut dyn FnMut(&mut ExprAt)) {
    match &mut p.kind {
        PassKindDef::Compute(DispatchDef::Groups(xyz) | DispatchDef::Threads(xyz)) => {
            xyz.iter_mut().for_each(&mut *f);
        }
        PassKindDef::Compute(DispatchDef::Indirect(_, offset)) => f(offset),
        PassKindDef::Fullscreen => {}
        PassKindDef::Render {
            vertices,
            instances,
            ..
        } => {
            f(vertices);
            f(instances);
        }
        PassKindDef::Draw(draw) => {
            f(&mut draw.depth_bias);
            f(&mut draw.slope_bias);
        }
        PassKindDef::Copy { region, .. } => {
            if let Some(r) = region {
                rect_exprs(r, f);
            }
        }
    }
    if let Some(e) = &mut p.enabled_if {
        f(e);
    }
    if let Some(r) = &mut p.viewport {
        rect_exprs(r, f);
    }
    for (_, e) in p.constants.iter_mut().chain(p.defines.iter_mut()) {
        f(e);
    }
    for v in p.uses.iter_mut().filter_map(|u| u.view.as_mut()) {
        for e in [&mut v.mip, &mut v.mips, &mut v.layer, &mut v.layers]
            .into_iter()
            .flatten()
        {
            f(e);
        }
    }
}

fn rect_exprs(r: &mut RectDef, f: &mut dyn FnMut(&mut ExprAt)) {
    r.xywh.iter_mut().for_each(f);
}
