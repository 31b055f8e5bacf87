//! wgpu work whose validation and out-of-memory errors come back as values instead of
//! reaching the device's uncaptured-error handler (which panics).

/// Runs `work` inside an out-of-memory and a validation error scope; the first error wgpu
/// reported during it, if any.
pub fn scoped<T>(device: &wgpu::Device, work: impl FnOnce() -> T) -> (T, Option<wgpu::Error>) {
    let validation = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let memory = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
    let value = work();
    // Scopes pop innermost first.
    let out_of_memory = crate::error_scope::pop(memory);
    let invalid = crate::error_scope::pop(validation);
    (value, out_of_memory.or(invalid))
}
