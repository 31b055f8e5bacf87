//! Several lights in `plan`: which light a pass or resource belongs to, and each light's share
//! of the plan for `plan --memory-table`, from the pass
//! set the frame graph gives it (`light_{k}/`, `light_{k}_scatter/` for a further light, the
//! frame's own passes for the first).

use epigraph_frame::stages::light_copy_of;
use epigraph_graph::plan::Plan;

/// Which light a resource or pass belongs to: `Some(k)` for light k's copy or shadow map
/// ([`light_copy_of`]), `Some(0)` for the first light's subgraphs and shadow map, `None` for
/// what all lights share.
pub fn owner(name: &str) -> Option<usize> {
    let first = ["scatter/", "brute/", "froxel/", "march/"];
    if name == "shadow_map" || first.iter().any(|p| name.starts_with(p)) {
        return Some(0);
    }
    light_copy_of(name)
}

/// Bytes of every live resource of each light, light 0 first (requested: each on its own,
/// before aliasing), and the bytes all lights share.
pub fn light_shares(plan: &Plan) -> (Vec<u64>, u64) {
    let lights = plan.params.get("lights").copied().unwrap_or(1.0).max(1.0) as usize;
    let mut shares = vec![0; lights];
    let mut shared = 0;
    for r in plan.resources.iter().filter(|r| r.lifetime.is_some()) {
        match owner(&r.name) {
            Some(k) if k < lights => shares[k] += r.bytes,
            _ => shared += r.bytes,
        }
    }
    (shares, shared)
}

/// One line per profile row with more than one light: each light's share in MiB.
pub fn light_share_line(profile: &str, plan: &Plan) -> Option<String> {
    let (shares, shared) = light_shares(plan);
    if shares.len() < 2 {
        return None;
    }
    let mib = |b: u64| format!("{:.3}", b as f64 / (1u64 << 20) as f64);
    let each: Vec<String> = shares
        .iter()
        .enumerate()
        .map(|(k, &b)| format!("light {k} {}", mib(b)))
        .collect();
    Some(format!(
        "{profile}: {}, shared {} (MiB requested, before aliasing)",
        each.join(", "),
        mib(shared)
    ))
}

#[cfg(test)]
mod tests {
    use super::owner;

    #[test]
    fn resources_belong_to_the_light_whose_pass_set_holds_them() {
        assert_eq!(owner("scatter/coordinates"), Some(0));
        assert_eq!(owner("shadow_map"), Some(0));
        assert_eq!(owner("shadow_map_3"), Some(3));
        assert_eq!(owner("light_2/shadow_map"), Some(2));
        assert_eq!(owner("light_12_scatter/scatter/coordinates"), Some(12));
        assert_eq!(owner("light_color"), None);
        assert_eq!(owner("black_radiance"), None);
        assert_eq!(owner("point_light_table"), None);
    }
}
