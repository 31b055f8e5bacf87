//! The named graph variants: which scattering subgraph, whether min/max trees are used, and
//! whether coloured shafts are forced off (otherwise they follow the scene).

use crate::error::FrameError;
use epigraph_graph::ParamSet;

/// One way of rendering the scattering.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Variant {
    /// The name `--variant` takes.
    pub name: &'static str,
    /// The per-pixel reference instead of epipolar sampling.
    pub brute_force: bool,
    /// 1D min/max binary trees in the epipolar ray march.
    pub use_trees: bool,
    /// `colored_shafts: 0` whatever the scene (no light-colour texture).
    pub uncolored: bool,
}

/// Every variant, the reference first.
pub const VARIANTS: &[Variant] = &[
    variant("brute_force", true, false, false),
    variant("brute_force_uncolored", true, false, true),
    variant("epipolar_no_trees", false, false, false),
    variant("epipolar_no_trees_uncolored", false, false, true),
    variant("epipolar", false, true, false),
    variant("epipolar_uncolored", false, true, true),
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
            set = set.with("use_trees", flag(self.use_trees));
        }
        if self.uncolored {
            set = set.with("colored_shafts", 0.0);
        }
        set
    }

    /// The host graph's resource holding the radiance with inscattering added.
    pub fn scattered(&self) -> &'static str {
        if self.brute_force {
            "scattered_brute"
        } else {
            "scattered_epipolar"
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
}
