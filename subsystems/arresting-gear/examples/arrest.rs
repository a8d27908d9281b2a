//! The design arrest on the rigid-geometry rig: prints the figures and the
//! wall time per simulated second.
//! `cargo run --release -p tailhook-arresting-gear --example arrest`

#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    for (mass, dt) in [(16500.0, 5e-5), (12000.0, 5e-5), (20000.0, 5e-5), (16500.0, 1e-5)] {
        let t0 = std::time::Instant::now();
        let o = common::arrest(common::matched(mass), mass, 60.0, 14e3 * common::G, dt);
        let wall = t0.elapsed().as_secs_f64();
        let l = o.ledger;
        println!(
            "m {mass:>6.0} kg dt {dt:.0e}: runout {:.2} m in {:.3} s, mean {:.3} g, peak {:.3} g, \
             T_purchase {:.0} kN, T_pendant {:.0} kN, x_max {:.3} m, p_max {:.1} MPa",
            o.runout,
            o.stop_time,
            o.mean_deceleration / common::G,
            o.peak_deceleration / common::G,
            o.peak_purchase_tension / 1e3,
            o.peak_pendant_tension / 1e3,
            o.peak_ram_stroke,
            o.peak_engine_pressure / 1e6
        );
        println!(
            "    ledger MJ: in {:.4} kin {:.4} strain {:.4} gas {:.4} engine {:.4} damper {:.4} friction {:.4}; \
             residual {:.3e} J ({:.2e} rel); global {:.3e} rel; {:.3} s wall per simulated s",
            l.work_in / 1e6,
            l.kinetic / 1e6,
            l.strain / 1e6,
            l.gas / 1e6,
            l.engine_dissipated / 1e6,
            l.damper_dissipated / 1e6,
            l.friction_dissipated / 1e6,
            l.residual(),
            l.residual() / l.work_in,
            (o.energy_in - o.rig_energy - l.work_in) / o.energy_in,
            wall / o.stop_time
        );
    }
}
