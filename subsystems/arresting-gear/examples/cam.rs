//! Prints the designed valve law (stroke, area) of the default setting.
//! `cargo run --release -p tailhook-arresting-gear --example cam`

fn main() {
    let gear = tailhook_arresting_gear::ArrestingGear::new(Default::default()).expect("valid parameters");
    let cam = gear.cam();
    println!("design hook force {:.1} kN, stroke end {:.4} m", cam.design_hook_force / 1e3, cam.stroke_end);
    for k in (0..=cam.area.len() - 1).step_by(20) {
        let x = cam.stroke_end * k as f64 / (cam.area.len() - 1) as f64;
        println!("x {x:.3} m  area {:.3} cm^2", cam.area[k] * 1e4);
    }
    println!("stable step {:.3e} s, end mass {:.1} kg", gear.stable_step(), gear.end_mass()[0]);
    println!("{:#?}", gear.reeving());
}
