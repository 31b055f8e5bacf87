// A syntax error on line 4, column 18.
@compute @workgroup_size(1)
fn main() {
    let x = 1.0 +;
}
