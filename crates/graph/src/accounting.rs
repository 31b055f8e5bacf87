//! Technique memory as the GDC 2013 slides count it: the technique's own data, without the
//! frame's back buffer, depth buffer, shadow map and camera-space z.

use crate::plan::{Placement, Plan, Resource, ResourceId};
use std::collections::BTreeSet;

/// Which resources of a plan count as technique memory.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Accounting {
    /// Local names (after the last `/`) of the frame's own resources, left out.
    pub scene: Vec<String>,
}

/// The technique's share of a plan's memory.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TechniqueMemory {
    /// Every counted live resource with its exact bytes, in plan order.
    pub resources: Vec<(ResourceId, u64)>,
    /// Sum of the counted resources, each on its own.
    pub requested_bytes: u64,
    /// What holds them with aliasing: each texture slot with a counted resident once, the
    /// arena bytes counted buffers cover (whole aligned blocks), imports at their size.
    pub allocated_bytes: u64,
}

impl Accounting {
    /// The slides' rule: the back buffer (here also the radiance the technique reads and the
    /// `scattered` output it writes in place of adding to the back buffer), the depth buffer,
    /// the shadow map, the light-colour texture, primitive array, mesh instances and
    /// base-colour textures (scene data like the shadow map) and camera-space z (counted with the scene's buffers) are left out, and so
    /// are the further lights' shadow maps, the black radiance they scatter against and each
    /// one's inscattering before it is added to the output. The point-light table,
    /// the epipolar textures, the min/max trees and the fix-up list (the screen stencil)
    /// count, whether the graph allocates or imports them. The froxel grid's and the march's
    /// outputs are left out as the epipolar one is; their volumes and half-resolution
    /// textures count. So are the sky's outputs; the atmosphere's tables count.
    pub fn slides() -> Self {
        let scene = [
            "back_buffer",
            "camera_depth",
            "shadow_map",
            "scene_radiance",
            "light_color",
            "primitives",
            "instances",
            "base_colors",
            "camera_z",
            "scattered",
            "scattered_epipolar",
            "scattered_brute",
            // The other methods' outputs, the same screen image in place of the back buffer.
            "scattered_froxel",
            "scattered_march",
            // Several lights: what the further lights scatter against, and each one's
            // inscattering, which is added to the frame's output at once.
            "black_radiance",
            "light_epipolar",
            "light_brute",
            "light_froxel",
            "light_march",
            // A planet's sky: the surfaces seen through the air, the frame's output.
            "sky_radiance",
            "sky_brute",
        ];
        Accounting {
            scene: scene.iter().map(|s| (*s).to_owned()).collect(),
        }
    }

    /// The outdoor chapter's rule (GPU Pro 5's table, docs/outdoor.md): besides the frame's
    /// own images and camera-space z, the sun's cascaded shadow map, the sky's transmittance
    /// and multiple-scattering tables (the atmosphere's memory, counted with its tables) and
    /// the screen-sized fix-up
    /// list (the chapter's table holds no screen-sized buffer) are left out. What counts is
    /// 40 bytes an epipolar sample, 4 bytes a min/max tree node of every marched cascade's
    /// slices, 16 bytes a slice and a slice in each marched cascade, and 40 bytes of
    /// dispatch arguments and counts.
    pub fn outdoor_chapter() -> Self {
        let mut rule = Self::slides();
        for name in [
            "cascade_shadow",
            "transmittance_table",
            "multiple_scattering_table",
            "fixup_list",
            "outdoor_scattered",
            "outdoor_brute",
        ] {
            rule.scene.push(name.to_owned());
        }
        rule
    }

    /// Whether `resource` is live and technique data under this rule.
    pub fn counts(&self, resource: &Resource) -> bool {
        let local = resource.name.rsplit('/').next().unwrap_or(&resource.name);
        // A further light's shadow map, `shadow_map_3`, is scene data as the first one is.
        let numbered = local
            .rsplit_once('_')
            .filter(|(_, n)| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
            .map_or(local, |(stem, _)| stem);
        resource.lifetime.is_some() && !self.scene.iter().any(|s| s == local || s == numbered)
    }

    /// The counted resources of `plan` and their bytes with and without aliasing.
    pub fn technique(&self, plan: &Plan) -> TechniqueMemory {
        let counted: Vec<&Resource> = plan.resources.iter().filter(|r| self.counts(r)).collect();
        let mut slots = BTreeSet::new();
        let mut arena_blocks = BTreeSet::new();
        let mut imported = 0;
        let align = plan.arena.alignment.max(1);
        for r in &counted {
            match r.placement {
                Placement::TextureSlot(slot) => {
                    slots.insert(slot);
                }
                // Blocks of the alignment: buffers sharing bytes over time count them once.
                Placement::Arena(offset) => {
                    arena_blocks.extend(offset / align..(offset + r.bytes).div_ceil(align));
                }
                Placement::Imported => imported += r.bytes,
                Placement::Unused => {}
            }
        }
        let slot_bytes: u64 = slots.iter().map(|&s| plan.texture_slots[s].bytes).sum();
        let arena_bytes = (arena_blocks.len() as u64 * align).min(plan.arena.size);
        TechniqueMemory {
            resources: counted.iter().map(|r| (r.id, r.bytes)).collect(),
            requested_bytes: counted.iter().map(|r| r.bytes).sum(),
            allocated_bytes: slot_bytes + arena_bytes + imported,
        }
    }
}
