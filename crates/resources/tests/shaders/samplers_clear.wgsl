// Depth only: the attachment's clear to 0 is the whole point.
@fragment
fn main() {}
