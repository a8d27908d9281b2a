//! Serves one FMU instance to a tailhook master over standard input and
//! output, so that a unit with `isolation = "process"` crashes or hangs in
//! this process, not the master's. Started by the master, not by hand.

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Err(e) = tailhook_interfaces::import::remote::serve(&args) {
        eprintln!("{}: {e}", tailhook_interfaces::import::remote::HOST_NAME);
        std::process::exit(2);
    }
}
