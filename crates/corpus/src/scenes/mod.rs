//! The corpus scenes, one module each, and what they share.

mod foliage_screen;
mod great_hall;
mod inside_shaft;
mod light_off_screen;
mod louvre_wall;
mod room_window;

use crate::document::{CameraSpec, Document, LightSpec, MaterialSpec, Part};
use crate::geometry::Geometry;
use crate::scene_file::{scene_file_text, SceneFileSpec};
use crate::CorpusError;

/// One corpus scene: its glTF content and its scene file.
#[derive(Debug, Clone, PartialEq)]
pub struct CorpusScene {
    /// The glTF content (its `name` is the scene's).
    pub document: Document,
    /// What the scene file adds.
    pub file: SceneFileSpec,
}

impl CorpusScene {
    /// The scene file's text.
    pub fn scene_file_text(&self) -> String {
        scene_file_text(self.document.name, &self.file, &self.document.light)
    }
}

/// Every corpus scene, in the order of docs/corpus.md.
pub fn all() -> Result<Vec<CorpusScene>, CorpusError> {
    Ok(vec![
        room_window::scene(),
        louvre_wall::scene(),
        great_hall::scene(),
        foliage_screen::scene()?,
        light_off_screen::scene(),
        inside_shaft::scene(),
    ])
}

/// Parts and materials as a scene adds them: each part under a material found or added by
/// name.
#[derive(Default)]
pub(crate) struct Content {
    pub parts: Vec<Part>,
    pub materials: Vec<MaterialSpec>,
}

impl Content {
    /// Adds `geometry` as the part `name` with `material`.
    pub fn add(&mut self, name: &'static str, material: MaterialSpec, geometry: Geometry) {
        let index = match self.materials.iter().position(|m| m.name == material.name) {
            Some(i) => i,
            None => {
                self.materials.push(material);
                self.materials.len() - 1
            }
        };
        self.parts.push(Part {
            name,
            geometry,
            material: index,
        });
    }

    /// The scene `name` of these parts, seen by `camera`, lit by `light`, its materials
    /// sampling `textures` (PNG files), with the scene file `file`.
    pub fn finish(
        self,
        name: &'static str,
        view: (CameraSpec, LightSpec),
        textures: Vec<Vec<u8>>,
        file: SceneFileSpec,
    ) -> CorpusScene {
        CorpusScene {
            document: Document {
                name,
                parts: self.parts,
                materials: self.materials,
                textures,
                camera: view.0,
                light: view.1,
            },
            file,
        }
    }
}
