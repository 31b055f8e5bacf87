//! Short text for plan items, shared by the text, JSON and DOT outputs.

use epigraph_graph::formats::format_name;
use epigraph_graph::plan::{
    Access, CullReason, Dispatch, Pass, PassKind, Placement, Plan, Resource, ResourceDesc, Role,
};

/// `compute threads 1280x720x1`, `fullscreen [x 96, y 0, 32x8]`, `copy a -> b`, ... with the
/// pass's constants after it and `cached` for a pass that reruns only on new uniforms.
pub fn kind(plan: &Plan, pass: &Pass) -> String {
    let constants: String = pass
        .constants
        .iter()
        .map(|c| format!(" {}={}", c.name, c.value))
        .collect();
    let viewport = pass
        .viewport
        .map_or(String::new(), |r| format!(" {}", rect(&r)));
    let cached = if pass.cached { " cached" } else { "" };
    format!("{}{viewport}{constants}{cached}", work(plan, &pass.kind))
}

fn work(plan: &Plan, kind: &PassKind) -> String {
    let name = |id: epigraph_graph::plan::ResourceId| plan.resources[id.0 as usize].name.clone();
    match kind {
        PassKind::Compute(Dispatch::Groups([x, y, z])) => format!("compute groups {x}x{y}x{z}"),
        PassKind::Compute(Dispatch::Threads([x, y, z])) => format!("compute threads {x}x{y}x{z}"),
        PassKind::Compute(Dispatch::Indirect { buffer, offset }) => {
            format!("compute indirect {}+{offset}", name(*buffer))
        }
        PassKind::Fullscreen => "fullscreen".to_owned(),
        PassKind::Render {
            vertices,
            instances,
        } => format!("render {vertices} vertices x {instances}"),
        PassKind::Draw(draw) => {
            let only = draw
                .only
                .as_ref()
                .map_or(String::new(), |tag| format!(" only {tag}"));
            format!("draw {}{only}", plan.geometry[draw.geometry].name)
        }
        PassKind::Copy { from, to, region } => {
            let at = region.map_or(String::new(), |r| format!(" {}", rect(&r)));
            format!("copy {} -> {}{at}", name(*from), name(*to))
        }
    }
}

/// `[x 96, y 0, 32x8]`.
pub fn rect(r: &epigraph_graph::plan::Rect) -> String {
    format!("[x {}, y {}, {}x{}]", r.x, r.y, r.width, r.height)
}

/// `StorageWrite`, `Color(clear, store)`, ...
pub fn access(a: &Access) -> String {
    let load = |l: &epigraph_graph::plan::LoadOp| match l {
        epigraph_graph::plan::LoadOp::Load => "load",
        epigraph_graph::plan::LoadOp::Clear(_) => "clear",
    };
    let store = |s: bool| if s { "store" } else { "discard" };
    match a {
        Access::Color { load: l, store: s } => format!("Color({}, {})", load(l), store(*s)),
        Access::Depth {
            load: l,
            write,
            store: s,
        } => format!(
            "Depth({}, {}, {})",
            load(l),
            if *write { "write" } else { "read-only" },
            store(*s)
        ),
        other => other.ron_name().to_owned(),
    }
}

/// `disabled (point_light)` or `no consumer`.
pub fn reason(r: &CullReason) -> String {
    match r {
        CullReason::Disabled { condition } => format!("disabled: enabled_if \"{condition}\" is 0"),
        CullReason::NoConsumer => "no export or history resource depends on it".to_owned(),
    }
}

/// `transient`, `import`, `export`, `history`.
pub fn role(r: Role) -> &'static str {
    match r {
        Role::Transient => "transient",
        Role::Import => "import",
        Role::Export => "export",
        Role::History => "history",
    }
}

/// `rgba16float 1280x720` or `buffer`.
pub fn descriptor(r: &Resource) -> String {
    match &r.desc {
        ResourceDesc::Texture(t) => {
            let mut s = format!("{} {}x{}", format_name(t.format), t.size[0], t.size[1]);
            if t.size[2] > 1 {
                s += &format!("x{}", t.size[2]);
            }
            if t.mip_level_count > 1 {
                s += &format!(" mips {}", t.mip_level_count);
            }
            s
        }
        ResourceDesc::Buffer(_) => "buffer".to_owned(),
    }
}

/// `slot 3`, `arena @256`, `imported`, `unused`.
pub fn placement(p: Placement) -> String {
    match p {
        Placement::Unused => "unused".to_owned(),
        Placement::Imported => "imported".to_owned(),
        Placement::TextureSlot(s) => format!("slot {s}"),
        Placement::Arena(o) => format!("arena @{o}"),
    }
}

/// Bytes with a MiB figure for reading.
pub fn bytes(b: u64) -> String {
    format!("{b} B ({:.2} MiB)", b as f64 / (1024.0 * 1024.0))
}
