//! Drives `TireFe` through the `Unit` trait as the export layer does.

#![allow(dead_code)]

use nalgebra::{UnitQuaternion, Vector3};
use tailhook_interfaces::UnitError;
use tailhook_interfaces::harness::UnitHarness;
use tailhook_tire_fe::TireFe;

pub struct Harness {
    pub inner: UnitHarness<TireFe>,
}

impl Harness {
    pub fn new() -> Self {
        Self { inner: UnitHarness::new() }
    }

    pub fn set(&mut self, name: &str, x: f64) {
        self.inner.set(name, x);
    }

    pub fn set_integer(&mut self, name: &str, x: i32) {
        self.inner.set_integer(name, x);
    }

    pub fn get(&self, name: &str) -> f64 {
        self.inner.get(name)
    }

    pub fn vec3(&self, prefix: &str) -> Vector3<f64> {
        Vector3::from_fn(|i, _| self.get(&format!("{prefix}[{}]", i + 1)))
    }

    pub fn set_vec3(&mut self, prefix: &str, x: Vector3<f64>) {
        for i in 0..3 {
            self.set(&format!("{prefix}[{}]", i + 1), x[i]);
        }
    }

    /// A level axle (spin axis +y) at height `z`, moving with `v`.
    pub fn set_level_axle(&mut self, x: f64, z: f64, v: Vector3<f64>) {
        self.set_vec3("axle.r", Vector3::new(x, 0.0, z));
        let q = UnitQuaternion::<f64>::identity().into_inner();
        for (i, c) in [q.w, q.i, q.j, q.k].into_iter().enumerate() {
            self.set(&format!("axle.q[{}]", i + 1), c);
        }
        self.set_vec3("axle.v", v);
        self.set_vec3("axle.w", Vector3::zeros());
    }

    pub fn initialize(&mut self) -> Result<(), UnitError> {
        self.inner.initialize()
    }

    pub fn step(&mut self, h: f64) -> Result<(), UnitError> {
        self.inner.step(h)
    }
}
