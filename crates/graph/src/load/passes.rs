//! A pass as written (kind, dispatch, shader, uses with their views, viewport, constants and
//! defines) as a positioned definition with full names.

use super::scope::{at_string, f, join, Scope};
use crate::flat::{
    At, DispatchDef, DrawDef, ExprAt, NameRef, PassDef, PassKindDef, RectDef, UseDef, UseKind,
    ViewDef,
};
use crate::schema::{DispatchDecl, PassDecl, PassKindDecl, RectDecl, UseDecl};
use crate::source::PathSeg;
use std::collections::BTreeMap;

pub(super) fn pass(p: &PassDecl, path: &[PathSeg], s: &Scope) -> PassDef {
    let kind_path = join(path, &[f("kind")]);
    let kind = match &p.kind {
        PassKindDecl::Compute { dispatch } => {
            let d = join(&kind_path, &[f("dispatch")]);
            let arg =
                |i: usize, e: &crate::schema::Expr| s.expr(&e.0, &join(&d, &[PathSeg::Index(i)]));
            PassKindDef::Compute(match dispatch {
                DispatchDecl::Groups(x, y, z) => {
                    DispatchDef::Groups([arg(0, x), arg(1, y), arg(2, z)])
                }
                DispatchDecl::Threads(x, y, z) => {
                    DispatchDef::Threads([arg(0, x), arg(1, y), arg(2, z)])
                }
                DispatchDecl::Indirect(buffer, offset) => DispatchDef::Indirect(
                    s.name_ref(buffer, &join(&d, &[PathSeg::Index(0)])),
                    arg(1, offset),
                ),
            })
        }
        PassKindDecl::Fullscreen => PassKindDef::Fullscreen,
        PassKindDecl::Render {
            vertices,
            instances,
            blend,
        } => PassKindDef::Render {
            vertices: s.expr(&vertices.0, &join(&kind_path, &[f("vertices")])),
            instances: s.expr(&instances.0, &join(&kind_path, &[f("instances")])),
            blend: *blend,
        },
        PassKindDecl::Draw {
            geometry,
            only,
            topology,
            cull,
            front_face,
            depth_bias,
            slope_bias,
            blend,
        } => PassKindDef::Draw(Box::new(DrawDef {
            geometry: At {
                value: geometry.clone(),
                location: s.at(&join(&kind_path, &[f("geometry")])),
            },
            only: only.clone(),
            topology: *topology,
            cull: *cull,
            front_face: *front_face,
            depth_bias: s.expr(&depth_bias.0, &join(&kind_path, &[f("depth_bias")])),
            slope_bias: s.expr(&slope_bias.0, &join(&kind_path, &[f("slope_bias")])),
            blend: *blend,
        })),
        PassKindDecl::Copy { from, to, region } => PassKindDef::Copy {
            from: s.name_ref(from, &join(&kind_path, &[f("from")])),
            to: s.name_ref(to, &join(&kind_path, &[f("to")])),
            region: region
                .as_ref()
                .map(|r| Box::new(rect(r, &join(&kind_path, &[f("region")]), s))),
        },
    };
    let uses = p
        .uses
        .iter()
        .enumerate()
        .map(|(i, u)| use_def(u, &join(path, &[f("uses"), PathSeg::Index(i)]), s))
        .collect();
    PassDef {
        name: At {
            value: format!("{}{}", s.names.prefix, p.name),
            location: s.at(path),
        },
        kind,
        shader: at_string(&p.shader, &join(path, &[f("shader")]), s),
        entry: at_string(&p.entry, &join(path, &[f("entry")]), s),
        vertex_entry: at_string(&p.vertex_entry, &join(path, &[f("vertex_entry")]), s),
        stage: at_string(&p.stage, &join(path, &[f("stage")]), s),
        uses,
        enabled_if: p
            .enabled_if
            .as_ref()
            .map(|e| s.expr(&e.0, &join(path, &[f("enabled_if")]))),
        viewport: p
            .viewport
            .as_ref()
            .map(|r| rect(r, &join(path, &[f("viewport")]), s)),
        constants: named_exprs(&p.constants, "constants", path, s),
        defines: named_exprs(&p.defines, "defines", path, s),
    }
}

/// A map of named expressions (`constants`, `defines`), each with its position.
fn named_exprs(
    map: &BTreeMap<String, crate::schema::Expr>,
    field: &'static str,
    path: &[PathSeg],
    s: &Scope,
) -> Vec<(At<String>, ExprAt)> {
    map.iter()
        .map(|(name, e)| {
            let at = join(path, &[f(field), PathSeg::key(name)]);
            let name = At {
                value: name.clone(),
                location: s.at(&at),
            };
            (name, s.expr(&e.0, &at))
        })
        .collect()
}

fn rect(r: &RectDecl, path: &[PathSeg], s: &Scope) -> RectDef {
    let field = |name: &'static str, e: &crate::schema::Expr| s.expr(&e.0, &join(path, &[f(name)]));
    RectDef {
        xywh: [
            field("x", &r.x),
            field("y", &r.y),
            field("width", &r.width),
            field("height", &r.height),
        ],
        location: s.at(path),
    }
}

fn use_def(u: &UseDecl, path: &[PathSeg], s: &Scope) -> UseDef {
    let kind = match u {
        UseDecl::Sampled(..) => UseKind::Sampled,
        UseDecl::Filtered(..) => UseKind::Filtered,
        UseDecl::StorageRead(..) => UseKind::StorageRead,
        UseDecl::StorageWrite(..) => UseKind::StorageWrite,
        UseDecl::StorageReadWrite(..) => UseKind::StorageReadWrite,
        UseDecl::Color(_, load, _) => UseKind::Color(load.clone()),
        UseDecl::Depth(_, load, write, _) => UseKind::Depth(load.clone(), *write),
        UseDecl::Uniform(_) => UseKind::Uniform,
    };
    let (name, view) = u.target();
    let name_path = join(path, &[PathSeg::Index(0)]);
    let mut name = if kind == UseKind::Uniform {
        // Uniform blocks are registered by the host under one global name, or the one a
        // subgraph's `uniforms` maps them to.
        NameRef {
            full: s.names.block(name),
            local: name.to_owned(),
            location: s.at(&name_path),
        }
    } else {
        s.name_ref(name, &name_path)
    };
    // The view is the payload's last element: after the name, a colour's load, a depth's
    // load and write.
    let view_index = match u {
        UseDecl::Color(..) => 2,
        UseDecl::Depth(..) => 3,
        _ => 1,
    };
    let view = view.map(|v| {
        let at = join(path, &[PathSeg::Index(view_index)]);
        let bound = |field: &'static str, e: &Option<crate::schema::Expr>| {
            e.as_ref().map(|e| s.expr(&e.0, &join(&at, &[f(field)])))
        };
        if let Some(binding) = &v.binding {
            name.local = binding.clone();
        }
        ViewDef {
            mip: bound("mip", &v.mip),
            mips: bound("mips", &v.mips),
            layer: bound("layer", &v.layer),
            layers: bound("layers", &v.layers),
            location: s.at(&at),
        }
    });
    UseDef {
        kind,
        name,
        view,
        location: s.at(path),
    }
}
