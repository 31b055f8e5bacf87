//! A file's geometry, textures and buffers as full-named, positioned definitions; a child's
//! declaration of a mapped import becomes a binding to the parent's resource instead.

use super::scope::{f, join, Scope};
use super::Loader;
use crate::flat::{At, BufferDef, GeometryDef, ImportBinding, TextureDef, TextureExtent};
use crate::schema::{BufferDecl, GeometryDecl, TextureDecl};
use crate::source::PathSeg;

impl Loader {
    pub(super) fn geometry(&mut self, geometry: &GeometryDecl, i: usize, s: &Scope) {
        let at = |segs: &[PathSeg]| {
            let mut path = vec![f("geometry"), PathSeg::Index(i)];
            path.extend_from_slice(segs);
            s.at(&path)
        };
        let attributes = geometry
            .attributes
            .iter()
            .enumerate()
            .map(|(j, a)| {
                let attr = [f("attributes"), PathSeg::Index(j)];
                (
                    At {
                        value: a.name.clone(),
                        location: at(&[attr[0].clone(), attr[1].clone(), f("name")]),
                    },
                    At {
                        value: a.format.clone(),
                        location: at(&[attr[0].clone(), attr[1].clone(), f("format")]),
                    },
                )
            })
            .collect();
        self.out.geometry.push(GeometryDef {
            name: At {
                value: geometry.name.clone(),
                location: at(&[f("name")]),
            },
            attributes,
            index: geometry.index.as_ref().map(|index| At {
                value: index.clone(),
                location: at(&[f("index")]),
            }),
        });
    }

    /// A child's declaration of a mapped import is replaced by the parent's resource.
    fn mapped_import(&mut self, local: &str, format: Option<At<String>>, s: &Scope) -> bool {
        let Some(site) = s.names.import_sites.get(local) else {
            return false;
        };
        self.out.bindings.push(ImportBinding {
            expected_format: format,
            import: local.to_owned(),
            parent: s.names.full(local),
            location: site.clone(),
        });
        true
    }

    pub(super) fn texture(&mut self, t: &TextureDecl, path: &[PathSeg], s: &Scope) {
        let format = At {
            value: t.format.clone(),
            location: s.at(&join(path, &[f("format")])),
        };
        if self.mapped_import(&t.name, Some(format.clone()), s) {
            return;
        }
        let e = |field: &str, x: &crate::schema::Expr| s.expr(&x.0, &join(path, &[f(field)]));
        self.out.textures.push(TextureDef {
            name: At {
                value: s.names.full(&t.name),
                location: s.at(path),
            },
            format,
            extent: TextureExtent {
                width: e("width", &t.width),
                height: e("height", &t.height),
                depth: e("depth", &t.depth),
                layers: e("layers", &t.layers),
                mips: e("mips", &t.mips),
            },
            dimension: t.dimension,
            history: t.history,
        });
    }

    pub(super) fn buffer(&mut self, b: &BufferDecl, path: &[PathSeg], s: &Scope) {
        if self.mapped_import(&b.name, None, s) {
            return;
        }
        self.out.buffers.push(BufferDef {
            name: At {
                value: s.names.full(&b.name),
                location: s.at(path),
            },
            size: s.expr(&b.size.0, &join(path, &[f("size")])),
            history: b.history,
        });
    }
}
