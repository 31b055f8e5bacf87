// Min/max tree nodes shared by every way of building the coarser levels: a node packs
// pack2x16float(min, max); level l of a slice starts at x = R * (1 - 2^(1-l)) and holds R / 2^l
// nodes. Min of mins and max of maxes of f16 values repack exactly. Rule: min_max_tree.rs.

fn combine(a: u32, b: u32) -> u32 {
    let x = unpack2x16float(a);
    let y = unpack2x16float(b);
    return pack2x16float(vec2(min(x.x, y.x), max(x.y, y.y)));
}

fn level_offset(r: u32, level: u32) -> u32 {
    return r - (r >> (level - 1u));
}
