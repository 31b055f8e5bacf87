//! The named graph variants: which scattering method (subgraph), whether min/max trees are
//! used, and whether coloured shafts are forced off (otherwise they follow the scene).

use crate::error::FrameError;
use epigraph_graph::{Errors, GraphError, ParamSet};

/// The scattering method a variant runs: one subgraph of `graphs/frame.ron`
/// (docs/methods.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// `graphs/brute_force.ron`, the per-pixel reference.
    BruteForce,
    /// `graphs/epipolar.ron`, epipolar sampling.
    Epipolar,
    /// `graphs/froxel.ron`, the camera-frustum grid.
    Froxel,
    /// `graphs/march.ron` at full resolution.
    March,
    /// `graphs/march.ron` at half resolution with a depth-aware upsample.
    MarchHalf,
}

impl Method {
    /// The host graph's `method` parameter selecting it (the reference has its own switch).
    fn param(self) -> f64 {
        match self {
            Method::BruteForce | Method::Epipolar => 0.0,
            Method::Froxel => 1.0,
            Method::March | Method::MarchHalf => 2.0,
        }
    }
}

/// One way of rendering the scattering.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Variant {
    /// The name `--variant` takes.
    pub name: &'static str,
    /// The per-pixel reference (`method` is [`Method::BruteForce`]).
    pub brute_force: bool,
    /// 1D min/max binary trees in the epipolar ray march.
    pub use_trees: bool,
    /// `colored_shafts: 0` whatever the scene (no light-colour texture).
    pub uncolored: bool,
    /// The scattering method.
    pub method: Method,
    /// Jittered samples: per pixel for the march (`march.jitter: 1`), per frame with temporal
    /// reprojection for the froxel grid (`temporal: 1`).
    pub jitter: bool,
}

/// Every variant, the reference first.
pub const VARIANTS: &[Variant] = &[
    variant("brute_force", true, false, false),
    variant("brute_force_uncolored", true, false, true),
    variant("epipolar_no_trees", false, false, false),
    variant("epipolar_no_trees_uncolored", false, false, true),
    variant("epipolar", false, true, false),
    variant("epipolar_uncolored", false, true, true),
    peer("froxel", Method::Froxel, false),
    peer("froxel_temporal", Method::Froxel, true),
    peer("march", Method::March, false),
    peer("march_half", Method::MarchHalf, false),
    peer("march_jittered", Method::March, true),
];

const fn variant(
    name: &'static str,
    brute_force: bool,
    use_trees: bool,
    uncolored: bool,
) -> Variant {
    Variant {
        name,
        brute_force,
        use_trees,
        uncolored,
        method: if brute_force {
            Method::BruteForce
        } else {
            Method::Epipolar
        },
        jitter: false,
    }
}

/// A variant of another method than epipolar sampling, with the scene's colouring.
const fn peer(name: &'static str, method: Method, jitter: bool) -> Variant {
    Variant {
        name,
        brute_force: false,
        use_trees: false,
        uncolored: false,
        method,
        jitter,
    }
}

impl Variant {
    /// The variant called `name`.
    pub fn by_name(name: &str) -> Result<&'static Variant, FrameError> {
        VARIANTS
            .iter()
            .find(|v| v.name == name)
            .ok_or_else(|| FrameError::UnknownVariant {
                name: name.to_owned(),
                known: names().join(", "),
            })
    }

    /// The parameter overrides that select it in `graphs/frame.ron`.
    pub fn overrides(&self) -> ParamSet {
        let mut set = ParamSet::default().with("brute_force", flag(self.brute_force));
        if !self.brute_force {
            set = set.with("method", self.method.param());
        }
        match self.method {
            Method::Epipolar => set = set.with("use_trees", flag(self.use_trees)),
            Method::March | Method::MarchHalf => {
                set = set
                    .with("march_half", flag(self.method == Method::MarchHalf))
                    .with("march.jitter", flag(self.jitter));
            }
            Method::Froxel => set = set.with("temporal", flag(self.jitter)),
            Method::BruteForce => {}
        }
        if self.uncolored {
            set = set.with("colored_shafts", 0.0);
        }
        set
    }

    /// Every override of a switch this variant sets ([`Self::overrides`]) to another value:
    /// the variant's switch would replace it without a word. The error is at the override
    /// and names the variants that set the value asked for.
    pub fn check_overrides(&self, overrides: &ParamSet) -> Result<(), Errors> {
        let mut errors = Errors::default();
        for (name, value) in self.overrides().iter() {
            let (Some(set), Some(at)) = (overrides.get(name), overrides.origin(name)) else {
                continue;
            };
            if set == value {
                continue;
            }
            let others: Vec<&str> = VARIANTS
                .iter()
                .filter(|v| v.overrides().get(name) == Some(set))
                .map(|v| v.name)
                .collect();
            let instead = if others.is_empty() {
                "no variant sets it so".to_owned()
            } else {
                format!("pick the variant {} instead", others.join(", "))
            };
            errors.push(GraphError::at(
                at,
                format!(
                    "`{name}` is set by the variant `{}` (to {value}): overriding it to {set} \
                     would not reach the frame; {instead}",
                    self.name
                ),
            ));
        }
        errors.into_result(())
    }

    /// Whether frames blend with earlier ones (the froxel grid's temporal reprojection).
    pub fn temporal(&self) -> bool {
        self.method == Method::Froxel && self.jitter
    }

    /// The host graph's resource holding the radiance with inscattering added.
    pub fn scattered(&self) -> &'static str {
        match self.method {
            Method::BruteForce => "scattered_brute",
            Method::Epipolar => "scattered_epipolar",
            Method::Froxel => "scattered_froxel",
            Method::March | Method::MarchHalf => "scattered_march",
        }
    }

    /// The brute-force variant this one is measured against (same colouring).
    pub fn reference(&self) -> &'static Variant {
        let name = if self.uncolored {
            "brute_force_uncolored"
        } else {
            "brute_force"
        };
        VARIANTS
            .iter()
            .find(|v| v.name == name)
            .unwrap_or(&VARIANTS[0])
    }
}

/// Every variant name, in table order.
pub fn names() -> Vec<&'static str> {
    VARIANTS.iter().map(|v| v.name).collect()
}

fn flag(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_found() {
        for v in VARIANTS {
            assert_eq!(Variant::by_name(v.name).map(|f| f.name).ok(), Some(v.name));
        }
        let err = Variant::by_name("epipolr").unwrap_err().to_string();
        assert!(err.starts_with("unknown variant `epipolr`; expected one of: brute_force,"));
    }

    #[test]
    fn overrides_select_the_subgraph_trees_and_colour() {
        let v = Variant::by_name("epipolar_no_trees_uncolored").unwrap();
        let o = v.overrides();
        assert_eq!(
            (
                o.get("brute_force"),
                o.get("use_trees"),
                o.get("colored_shafts")
            ),
            (Some(0.0), Some(0.0), Some(0.0))
        );
        assert_eq!(v.reference().name, "brute_force_uncolored");
        let b = Variant::by_name("brute_force").unwrap();
        assert_eq!(
            (b.overrides().get("use_trees"), b.scattered()),
            (None, "scattered_brute")
        );
        assert_eq!(b.reference().name, "brute_force");
    }

    #[test]
    fn an_override_of_a_variant_switch_is_an_error_at_the_override() {
        let v = Variant::by_name("epipolar").unwrap();
        let mut set = ParamSet::default();
        set.parse_set("use_trees=0").unwrap();
        let errors = v.check_overrides(&set).unwrap_err();
        assert_eq!(errors.list().len(), 1, "{errors}");
        let e = &errors.list()[0];
        assert_eq!(e.location.file, std::path::Path::new("--set"));
        assert_eq!(
            e.message,
            "`use_trees` is set by the variant `epipolar` (to 1): overriding it to 0 would not \
             reach the frame; pick the variant epipolar_no_trees, epipolar_no_trees_uncolored \
             instead"
        );
        // The same value, and switches the variant leaves alone, are fine.
        assert!(v
            .check_overrides(&ParamSet::default().with("use_trees", 1.0))
            .is_ok());
        let froxel = Variant::by_name("froxel").unwrap();
        assert!(froxel.check_overrides(&set).is_ok());
        let far = froxel.check_overrides(&ParamSet::default().with("method", 7.0));
        assert!(far
            .unwrap_err()
            .to_string()
            .ends_with("no variant sets it so"));
    }

    #[test]
    fn peer_methods_select_their_subgraph_and_read_its_export() {
        let f = Variant::by_name("froxel").unwrap();
        let o = f.overrides();
        assert_eq!(
            (o.get("brute_force"), o.get("method"), o.get("use_trees")),
            (Some(0.0), Some(1.0), None)
        );
        assert_eq!(f.scattered(), "scattered_froxel");
        assert_eq!(o.get("temporal"), Some(0.0));
        let t = Variant::by_name("froxel_temporal").unwrap();
        assert_eq!(
            (t.overrides().get("method"), t.overrides().get("temporal")),
            (Some(1.0), Some(1.0))
        );
        let h = Variant::by_name("march_half").unwrap().overrides();
        assert_eq!(
            (h.get("method"), h.get("march_half"), h.get("march.jitter")),
            (Some(2.0), Some(1.0), Some(0.0))
        );
        let j = Variant::by_name("march_jittered").unwrap();
        assert_eq!(
            (
                j.overrides().get("march.jitter"),
                j.scattered(),
                j.reference().name
            ),
            (Some(1.0), "scattered_march", "brute_force")
        );
    }
}
