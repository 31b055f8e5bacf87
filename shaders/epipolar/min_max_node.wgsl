// Min/max tree nodes shared by every way of building the coarser levels: a node packs
// pack2x16float(min, max); level l of a slice starts at x = R * (1 - 2^(1-l)) and holds R / 2^l
// nodes. Min of mins and max of maxes of f16 values repack exactly; the walks of
// march_core.wgsl and outdoor_march.wgsl climb them alike. Rule: min_max_tree.rs.

fn combine(a: u32, b: u32) -> u32 {
    let x = unpack2x16float(a);
    let y = unpack2x16float(b);
    return pack2x16float(vec2(min(x.x, y.x), max(x.y, y.y)));
}

fn level_offset(r: u32, level: u32) -> u32 {
    return r - (r >> (level - 1u));
}

// The coarsest level the walk may take at sample k: k aligned to it, its 2^level samples
// inside the ray's (k + 2^level - 1 <= last) and the row's (k + 2^level <= r).
fn walk_level(k: i32, last: i32, r: i32, levels: u32) -> u32 {
    let room = min(last - k + 1, r - k);
    if k < 0 || room <= 0 {
        return 0u;
    }
    var level = min(levels, firstLeadingBit(u32(room)));
    if k > 0 {
        level = min(level, firstTrailingBit(u32(k)));
    }
    return level;
}
