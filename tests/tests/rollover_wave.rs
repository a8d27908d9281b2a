//! Seed 4.2's rollover at d = 10 m: the main tires strike the pendant at
//! 60 m/s and press it into the deck, and a transverse wave runs from each
//! tire to the pendant's centre (seed fig. 15: the bending wave reaches the
//! middle at 0.03 s). Issue 15 asks for its arrival against the distance
//! over sqrt(T / m), with the tension named.

use std::path::Path;
use tailhook_master::scenario::{key_path, load_with};
use tailhook_tests::{ensure_plugins, workspace_root};

/// Pendant mass per metre, kg/m (the cable's default, API 9A).
const MASS_PER_LENGTH: f64 = 4.4;
/// Main tire section width, m (tire-point's default, 11.5 in).
const TIRE_WIDTH: f64 = 0.292;
/// Depression of a station that marks the front's arrival, m.
const FRONT: f64 = 5e-3;

/// The recording's columns by name (without the unit) and its rows.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header =
        lines.next().unwrap().split(',').map(|h| h.split(" [").next().unwrap_or(h).to_string()).collect::<Vec<_>>();
    let rows = lines.map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect()).collect();
    (header, rows)
}

/// The level landing at d = 10 m through the tires' crossing, recorded
/// every macro step, with `level` as the cable unit.
fn rollover(level: &str, out: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    ensure_plugins();
    let edits = [
        ("master.stop_time", toml::Value::Float(0.12)),
        ("master.record_every", toml::Value::Float(1e-4)),
        ("units.uav.parameters.x0", toml::Value::Float(-10.0)),
        ("units.cable.plugin", toml::Value::String(level.into())),
    ]
    .map(|(k, v)| (key_path(k).unwrap(), v));
    let scenario = load_with(&workspace_root().join("scenarios/paper/engagement.toml"), &edits).unwrap();
    let opts = tailhook_master::RunOptions { out_dir: out.to_path_buf(), csv: true, ..Default::default() };
    let outcome = tailhook_master::run(&scenario, &opts).unwrap();
    assert!(outcome.failure.is_none(), "{:?}", outcome.failure);
    read_csv(&out.join("recording.csv"))
}

/// cable-string (a string: no bending stiffness, so the front is sharp):
/// both mains touch the pendant at 88.9-89.0 ms with their inner edges
/// 1.954 m from its centre. Their impact, like the hook's, strikes the
/// pendant transversely (the tire's face meets it at about 40 m/s) and
/// raises its tension from the 7 kN pretension to 50-180 kN within 2 ms
/// (the longitudinal wave, 3015 m/s). The depression's front runs on that
/// tension: its position is the integral of sqrt(T(t) / m) from the tire's
/// inner edge, T the mean tension of the elements between the tire and the
/// centre, recorded every macro step. Measured (5 mm front, arrival /
/// closed form): 4.2 / 3.9, 7.1 / 6.7, 10.6 / 10.0, 14.0 / 13.4 and, at the
/// centre, 16.1 / 15.8 ms at 0.50, 0.85, 1.20, 1.60 and 1.95 m; bound the
/// issue's 10 %. On the pretension alone the centre would be reached after
/// 49 ms; the seed's 0.03 s is that speed over 1.3 m, so its pendant kept
/// its pretension while the tires crossed it, ours does not.
///
/// cable-fe, measured and not asserted: the bending stiffness sends short
/// waves ahead (the 5 mm front reaches 1.6 m at 8.4 ms, before it reaches
/// 1.2 m), and its 20 mm front reaches the centre at 15.0 ms against the
/// same closed form's 16.7.
#[test]
fn the_rollover_wave_runs_on_the_tension_the_tires_strike_into_the_pendant() {
    let dir = tempfile::tempdir().unwrap();
    let (header, rows) = rollover("cable-string", dir.path());
    let col = |name: &str| header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"));
    let points = (1..).take_while(|k| header.iter().any(|h| *h == format!("cable.node_y[{k}]"))).count();
    let (ny, nz, nt): (Vec<_>, Vec<_>, Vec<_>) = (1..=points)
        .map(|k| {
            (
                col(&format!("cable.node_y[{k}]")),
                col(&format!("cable.node_z[{k}]")),
                col(&format!("cable.tension[{k}]")),
            )
        })
        .fold((vec![], vec![], vec![]), |mut a, (y, z, t)| {
            a.0.push(y);
            a.1.push(z);
            a.2.push(t);
            a
        });
    let (left, right) = (col("cable.tire_mlg_left_force"), col("cable.tire_mlg_right_force"));
    let touch = rows.iter().position(|r| r[left] > 0.0 || r[right] > 0.0).expect("the mains touch the pendant");
    let t0 = rows[touch][0];
    assert!((0.088..0.090).contains(&t0), "first touch at {t0} s");
    let axle = rows[touch][col("gear_mlg_left.axle.r[2]")].abs();
    let edge = axle - 0.5 * TIRE_WIDTH;
    // Stations from the left tire's inner edge to the centre, in order.
    let y0: Vec<f64> = ny.iter().map(|&c| rows[0][c]).collect();
    let stations: Vec<usize> = (0..points).filter(|&k| y0[k] > -edge + 0.3 && y0[k] <= 1e-6).collect();
    assert!(stations.len() >= 4, "stations {stations:?} at {y0:?}");
    // The front's closed-form position: integral of sqrt(T / m) from the
    // touch, T the mean tension of the elements at the stations.
    let dt = rows[1][0] - rows[0][0];
    let mut reach = 0.0;
    let mut predicted: Vec<Option<f64>> = vec![None; points];
    for r in &rows[touch..] {
        let t = stations.iter().map(|&k| r[nt[k]]).sum::<f64>() / stations.len() as f64;
        reach += (t.max(0.0) / MASS_PER_LENGTH).sqrt() * dt;
        for &k in &stations {
            if predicted[k].is_none() && reach >= y0[k] + edge {
                predicted[k] = Some(r[0] - t0);
            }
        }
    }
    for &k in &stations {
        let z_before = rows[touch - 1][nz[k]];
        let arrival = rows[touch..].iter().find(|r| z_before - r[nz[k]] > FRONT).map(|r| r[0] - t0);
        let (arrival, predicted) =
            (arrival.expect("the front arrives"), predicted[k].expect("the closed form reaches"));
        println!(
            "station {:.2} m from the tire: front at {:.2} ms, closed form {:.2} ms ({:+.1} %)",
            y0[k] + edge,
            1e3 * arrival,
            1e3 * predicted,
            100.0 * (arrival / predicted - 1.0)
        );
        assert!((arrival / predicted - 1.0).abs() < 0.1, "station y = {}: {arrival} s against {predicted} s", y0[k]);
    }
    let on_pretension = edge / (7e3 / MASS_PER_LENGTH).sqrt();
    let centre = *stations.last().unwrap();
    assert!(predicted[centre].unwrap() < 0.5 * on_pretension, "the tension at the contact is the pretension");
}
