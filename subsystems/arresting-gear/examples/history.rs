//! Time history of the design arrest on the rigid-geometry rig of the tests.
//! `cargo run --release -p tailhook-arresting-gear --example history`

#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    let mass = 16500.0;
    common::arrest_traced(common::matched(mass), mass, 60.0, 14e3 * common::G, 5e-5, 1000);
}
