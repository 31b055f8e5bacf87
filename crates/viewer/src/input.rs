//! Keys and mouse held since the last frame, turned into camera and light moves.

use crate::fly::{drag_light, fly, look, step_light, LOOK_PER_PIXEL};
use std::collections::BTreeSet;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::keyboard::{KeyCode, PhysicalKey};

/// Input state between frames.
#[derive(Debug)]
pub struct Input {
    held: BTreeSet<KeyCode>,
    dragging: bool,
    shift: bool,
    cursor: Option<(f64, f64)>,
    /// Drag since the last frame, pixels.
    drag: (f64, f64),
    /// Fly speed, scene units per second.
    pub speed: f64,
    /// F1 was pressed since the last frame.
    pub toggle_overlay: bool,
    /// F12 was pressed since the last frame.
    pub take_screenshot: bool,
}

impl Input {
    /// No keys held, moving at `speed`.
    pub fn new(speed: f64) -> Input {
        Input {
            held: BTreeSet::new(),
            dragging: false,
            shift: false,
            cursor: None,
            drag: (0.0, 0.0),
            speed,
            toggle_overlay: false,
            take_screenshot: false,
        }
    }

    /// Takes a window event the overlay did not consume.
    pub fn event(&mut self, event: &WindowEvent) {
        match event {
            WindowEvent::KeyboardInput { event, .. } => {
                let PhysicalKey::Code(code) = event.physical_key else {
                    return;
                };
                match event.state {
                    ElementState::Pressed => {
                        if code == KeyCode::F1 && !event.repeat {
                            self.toggle_overlay = true;
                        }
                        if code == KeyCode::F12 && !event.repeat {
                            self.take_screenshot = true;
                        }
                        self.held.insert(code);
                    }
                    ElementState::Released => {
                        self.held.remove(&code);
                    }
                }
            }
            WindowEvent::ModifiersChanged(m) => self.shift = m.state().shift_key(),
            WindowEvent::MouseInput {
                state,
                button: MouseButton::Left,
                ..
            } => self.dragging = *state == ElementState::Pressed,
            WindowEvent::CursorMoved { position, .. } => {
                if let (true, Some((x, y))) = (self.dragging, self.cursor) {
                    self.drag.0 += position.x - x;
                    self.drag.1 += position.y - y;
                }
                self.cursor = Some((position.x, position.y));
            }
            WindowEvent::MouseWheel { delta, .. } => {
                let lines = match delta {
                    MouseScrollDelta::LineDelta(_, y) => f64::from(*y),
                    MouseScrollDelta::PixelDelta(p) => p.y / 40.0,
                };
                self.speed = (self.speed * 1.2f64.powf(lines)).clamp(1e-3, 1e6);
            }
            WindowEvent::Focused(false) => self.held.clear(),
            _ => {}
        }
    }

    fn axis(&self, plus: KeyCode, minus: KeyCode) -> f64 {
        let on = |k| f64::from(u8::from(self.held.contains(&k)));
        on(plus) - on(minus)
    }

    /// Moves the camera and the light for `dt` seconds of held keys and the drag since the
    /// last call; whether anything moved.
    pub fn apply(
        &mut self,
        dt: f64,
        camera: &mut epigraph_scene::camera::Camera,
        light: &mut epigraph_scene::light::Light,
    ) -> bool {
        let mut moved = false;
        let (dx, dy) = std::mem::take(&mut self.drag);
        if dx != 0.0 || dy != 0.0 {
            if self.shift {
                drag_light(light, dx, dy, self.speed);
            } else {
                look(camera, dx * LOOK_PER_PIXEL, -dy * LOOK_PER_PIXEL);
            }
            moved = true;
        }
        let step = self.speed * dt;
        let forward = self.axis(KeyCode::KeyW, KeyCode::KeyS) * step;
        let right = self.axis(KeyCode::KeyD, KeyCode::KeyA) * step;
        let up = self.axis(KeyCode::KeyE, KeyCode::KeyQ) * step;
        if forward != 0.0 || right != 0.0 || up != 0.0 {
            fly(camera, forward, right, up);
            moved = true;
        }
        let keys = [
            self.axis(KeyCode::ArrowRight, KeyCode::ArrowLeft),
            self.axis(KeyCode::PageUp, KeyCode::PageDown),
            self.axis(KeyCode::ArrowDown, KeyCode::ArrowUp),
        ];
        if keys != [0.0; 3] {
            step_light(light, keys, self.speed, dt);
            moved = true;
        }
        moved
    }
}
