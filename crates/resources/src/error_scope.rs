//! Popping a wgpu error scope. Natively wgpu answers at once and the answer is waited for; on
//! the web the browser answers after the current task, and waiting would block the page's
//! only thread forever, so the answer is collected later ([`late_errors`]).

#[cfg(target_arch = "wasm32")]
use std::cell::RefCell;

/// The error `scope` caught, when the answer is available now (always, natively).
#[cfg(not(target_arch = "wasm32"))]
pub(crate) fn pop(scope: wgpu::ErrorScopeGuard) -> Option<wgpu::Error> {
    pollster::block_on(scope.pop())
}

/// `None`: the browser answers after this task; a caught error reaches [`late_errors`].
#[cfg(target_arch = "wasm32")]
pub(crate) fn pop(scope: wgpu::ErrorScopeGuard) -> Option<wgpu::Error> {
    let answer = scope.pop();
    wasm_bindgen_futures::spawn_local(async move {
        if let Some(e) = answer.await {
            LATE.with(|late| late.borrow_mut().push(e.to_string()));
        }
    });
    None
}

#[cfg(target_arch = "wasm32")]
thread_local! {
    static LATE: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

/// The errors wgpu reported, since the last call, for work whose error scope could not be
/// waited for (on the web: a validation or out-of-memory error of a frame, a pipeline or a
/// binding, which natively comes back from the call itself). Always empty natively.
pub fn late_errors() -> Vec<String> {
    #[cfg(target_arch = "wasm32")]
    return LATE.with(|late| std::mem::take(&mut *late.borrow_mut()));
    #[cfg(not(target_arch = "wasm32"))]
    Vec::new()
}
