//! Uniform blocks bound as storage, read once per invocation: a private copy made at the top
//! of each entry point that uses the block, which every later read goes to.
//!
//! Mesa 22's llvmpipe gathers a storage read lane by lane with a bounds check, so a kernel
//! that reads its parameters inside its loops pays that on every iteration; a private copy
//! lives in registers after the first read. Values read from storage are never inlined by
//! lavapipe, so the pipeline is compiled once.
//!
//! Only compute entry points copy: a fragment shader runs once per pixel quad, where copying
//! every block costs more than the few reads it makes (measured on lavapipe: the ray-cast
//! camera pass 546 ms copied against 375 ms read in place, at 640x360); render passes read
//! uniform buffers through the opaque index instead (`crate::opaque_uniforms`).

use naga::{
    AddressSpace, Block, Expression, Function, GlobalVariable, Handle, Module, Range, Span,
    Statement,
};

/// Largest block copied, in bytes: a bigger one (an array of many elements) would spill
/// to scratch memory per invocation, so it stays read in place.
pub const MAX_COPIED_BYTES: u32 = 4096;

/// Copies each of `globals` (storage globals of `module`, described by `info`) into a
/// private variable at the entry points that use it, and points every read at the copy;
/// globals over [`MAX_COPIED_BYTES`], or used by an entry point that is not a compute one,
/// are left alone. Returns how many were copied.
pub fn copy_at_entry(
    module: &mut Module,
    info: &naga::valid::ModuleInfo,
    globals: &[Handle<GlobalVariable>],
) -> usize {
    let mut copied = 0;
    for &global in globals {
        let var = &module.global_variables[global];
        let users: Vec<usize> = (0..module.entry_points.len())
            .filter(|&i| !info.get_entry_point(i)[global].is_empty())
            .collect();
        let compute_only = users
            .iter()
            .all(|&i| module.entry_points[i].stage == naga::ShaderStage::Compute);
        if !compute_only || module.types[var.ty].inner.size(module.to_ctx()) > MAX_COPIED_BYTES {
            continue;
        }
        let copy = module.global_variables.append(
            GlobalVariable {
                name: var.name.as_ref().map(|n| format!("{n}_entry_copy")),
                space: AddressSpace::Private,
                binding: None,
                ty: var.ty,
                init: None,
                memory_decorations: naga::MemoryDecorations::empty(),
            },
            Span::UNDEFINED,
        );
        for (_, function) in module.functions.iter_mut() {
            redirect(function, global, copy);
        }
        for &index in &users {
            // An entry point that never reads the block must not start binding it.
            let entry = &mut module.entry_points[index];
            redirect(&mut entry.function, global, copy);
            prepend_copy(&mut entry.function, global, copy);
        }
        copied += 1;
    }
    copied
}

/// Every `GlobalVariable(from)` expression of `function` names `to` instead.
fn redirect(function: &mut Function, from: Handle<GlobalVariable>, to: Handle<GlobalVariable>) {
    for (_, expression) in function.expressions.iter_mut() {
        if let Expression::GlobalVariable(g) = expression {
            if *g == from {
                *g = to;
            }
        }
    }
}

/// `copy = source;` as the first statement of `function`.
fn prepend_copy(
    function: &mut Function,
    source: Handle<GlobalVariable>,
    copy: Handle<GlobalVariable>,
) {
    let exprs = &mut function.expressions;
    let from = exprs.append(Expression::GlobalVariable(source), Span::UNDEFINED);
    let value = exprs.append(Expression::Load { pointer: from }, Span::UNDEFINED);
    let to = exprs.append(Expression::GlobalVariable(copy), Span::UNDEFINED);
    function.body.splice(
        0..0,
        Block::from_vec(vec![
            Statement::Emit(Range::new_from_bounds(value, value)),
            Statement::Store { pointer: to, value },
        ]),
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use naga::valid::{Capabilities, ValidationFlags, Validator};

    const SOURCE: &str = "
struct Params { scale: f32, count: u32, bias: vec2<f32> }
@group(0) @binding(0) var<storage, read> params: Params;
@group(0) @binding(1) var<storage, read_write> out: array<f32>;
fn scaled(x: f32) -> f32 { return x * params.scale; }
@compute @workgroup_size(1)
fn main() {
    var sum = 0.0;
    for (var i = 0u; i < params.count; i++) { sum += scaled(f32(i)) + params.bias.y; }
    out[0] = sum;
}
@compute @workgroup_size(1)
fn other() { out[1] = 1.0; }
";

    fn validate(module: &Module) -> naga::valid::ModuleInfo {
        Validator::new(ValidationFlags::all(), Capabilities::default())
            .validate(module)
            .expect("the module validates")
    }

    fn global_named(module: &Module, name: &str) -> Handle<GlobalVariable> {
        let mut found = module.global_variables.iter();
        found
            .find(|(_, v)| v.name.as_deref() == Some(name))
            .unwrap()
            .0
    }

    #[test]
    fn reads_go_to_a_private_copy_made_first_in_the_entry_points_that_use_the_block() {
        let mut module = naga::front::wgsl::parse_str(SOURCE).unwrap();
        let info = validate(&module);
        let params = global_named(&module, "params");
        assert_eq!(copy_at_entry(&mut module, &info, &[params]), 1);
        let info = validate(&module);
        let copy = global_named(&module, "params_entry_copy");
        assert_eq!(module.global_variables[copy].space, AddressSpace::Private);
        // `main` reads the storage block once (the copy) and the copy everywhere else;
        // `other` never touches either.
        let main = info.get_entry_point(0);
        assert!(main[params].contains(naga::valid::GlobalUse::READ));
        assert!(main[copy].contains(naga::valid::GlobalUse::WRITE));
        assert!(info.get_entry_point(1)[params].is_empty());
        assert!(info.get_entry_point(1)[copy].is_empty());
        let helper = module.functions.iter().next().unwrap().0;
        assert!(info[helper][params].is_empty());
        assert!(!info[helper][copy].is_empty());
        let body: Vec<&Statement> = module.entry_points[0].function.body.iter().collect();
        assert!(matches!(body.get(1), Some(Statement::Store { .. })));
    }

    #[test]
    fn blocks_a_fragment_entry_point_reads_are_read_in_place() {
        let source = "@group(0) @binding(0) var<storage, read> tint: vec4<f32>;
             fn shade() -> vec4<f32> { return tint; }
             @fragment fn fs() -> @location(0) vec4<f32> { return shade(); }
             @compute @workgroup_size(1) fn cs() { _ = shade(); }";
        let mut module = naga::front::wgsl::parse_str(source).unwrap();
        let info = validate(&module);
        let tint = module.global_variables.iter().next().unwrap().0;
        assert_eq!(copy_at_entry(&mut module, &info, &[tint]), 0);
        assert_eq!(module.global_variables.len(), 1);
    }

    #[test]
    fn blocks_over_the_limit_are_read_in_place() {
        let source = format!(
            "@group(0) @binding(0) var<storage, read> big: array<vec4<f32>, {}>;
             @compute @workgroup_size(1) fn main() {{ _ = big[0]; }}",
            MAX_COPIED_BYTES / 16 + 1
        );
        let mut module = naga::front::wgsl::parse_str(&source).unwrap();
        let info = validate(&module);
        let big = module.global_variables.iter().next().unwrap().0;
        assert_eq!(copy_at_entry(&mut module, &info, &[big]), 0);
        assert_eq!(module.global_variables.len(), 1);
    }
}
