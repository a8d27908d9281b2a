//! Archives and model descriptions made to break the importer (issue 16,
//! items 3, 5, 6 and the absolute entries of 12): each is refused with a
//! message naming the archive, or unpacked within its bounds; none aborts
//! the process or writes outside the unpack folder.

use std::io::Write;
use std::path::Path;
use tailhook_interfaces::import::Fmu;
use tailhook_interfaces::import::archive::{UnpackLimits, unpack_within};
use tailhook_tests::build_c_fixture;

/// Bytes of the small entry the zip64 test claims a terabyte for.
const CONTENT: &[u8] = b"<fmiModelDescription/>";

/// An archive of `entries` (name, bytes), deflated, or stored when `store`.
fn archive(path: &Path, entries: &[(&str, &[u8])], store: bool, zip64: bool) {
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let method = if store { zip::CompressionMethod::Stored } else { zip::CompressionMethod::Deflated };
    let opts = zip::write::SimpleFileOptions::default().compression_method(method).large_file(zip64);
    for (name, data) in entries {
        zip.start_file(*name, opts).unwrap();
        zip.write_all(data).unwrap();
    }
    zip.finish().unwrap();
}

/// Regression (issue 16, item 3): a zip64 entry claiming 1 TiB made the
/// importer allocate what it claimed (`memory allocation of 1099511627776
/// bytes failed`, the process aborted) and one claiming 2^64 panicked
/// (`capacity overflow`). The claim is written into both of the entry's
/// zip64 size fields; the importer now reads what is there, in blocks.
#[test]
fn zip64_entry_claiming_a_terabyte_does_not_abort() {
    let d = tempfile::tempdir().unwrap();
    let fmu = d.path().join("claims.fmu");
    archive(&fmu, &[("modelDescription.xml", CONTENT)], true, true);
    let original = std::fs::read(&fmu).unwrap();
    // The zip64 extra field: tag 0x0001, its length, then the uncompressed
    // and compressed sizes (8 bytes each).
    let size = (CONTENT.len() as u64).to_le_bytes();
    let mut patched = 0;
    for claim in [1u64 << 40, u64::MAX] {
        let mut b = original.clone();
        for i in 0..b.len().saturating_sub(20) {
            if b[i..i + 2] == [1, 0] && b[i + 4..i + 12] == size {
                b[i + 4..i + 12].copy_from_slice(&claim.to_le_bytes());
                patched += 1;
            }
        }
        std::fs::write(&fmu, &b).unwrap();
        let dest = d.path().join(format!("unpack-{claim}"));
        std::fs::create_dir_all(&dest).unwrap();
        // Either refused with a message or unpacked to what is really there.
        match unpack_within(&fmu, &dest, &UnpackLimits::default()) {
            Ok(()) => {
                let written = std::fs::read(dest.join("modelDescription.xml")).unwrap();
                println!("claim {claim}: unpacked {} bytes", written.len());
                assert!(written.len() <= CONTENT.len(), "{} bytes written", written.len());
            }
            Err(e) => {
                println!("claim {claim}: {e}");
                assert!(e.to_string().contains("claims.fmu"), "{e}")
            }
        }
    }
    assert!(patched >= 1, "no zip64 size field found to patch");
}

/// Regression (issue 16, item 6): a 4.6 MB archive of 2 GiB of zeros used
/// 2.1 GB of memory and wrote until the temporary file system was full.
/// 8 MiB of zeros deflates to about 8 kB (ratio about 1000): refused by the
/// default ratio bound (200) and, with the ratio unbounded, by a 1 MiB cap
/// on the total; either way with a message naming the archive and the
/// limit, and no more than the cap on disk.
#[test]
fn zip_bomb_is_refused_under_its_caps() {
    let d = tempfile::tempdir().unwrap();
    let fmu = d.path().join("bomb.fmu");
    let zeros = vec![0u8; 8 << 20];
    archive(&fmu, &[("modelDescription.xml", CONTENT), ("resources/zeros.bin", &zeros)], false, false);
    assert!(std::fs::metadata(&fmu).unwrap().len() < 100_000);
    let dest = d.path().join("ratio");
    std::fs::create_dir_all(&dest).unwrap();
    let e = unpack_within(&fmu, &dest, &UnpackLimits::default()).unwrap_err().to_string();
    assert!(e.contains("bomb.fmu") && e.contains("200 times") && e.contains("zip bomb"), "{e}");
    let dest = d.path().join("total");
    std::fs::create_dir_all(&dest).unwrap();
    let cap = UnpackLimits { max_total_bytes: 1 << 20, max_ratio: u64::MAX, ..UnpackLimits::default() };
    let e = unpack_within(&fmu, &dest, &cap).unwrap_err().to_string();
    assert!(
        e.contains("bomb.fmu") && e.contains("more than 1048576 bytes") && e.contains("TAILHOOK_FMU_MAX_UNPACKED"),
        "{e}"
    );
    let on_disk = std::fs::metadata(dest.join("resources/zeros.bin")).map(|m| m.len()).unwrap_or(0);
    assert!(on_disk <= 1 << 20, "{on_disk} bytes written past the cap");
    // An archive inside the bounds unpacks: the same entries, 1 MiB of
    // zeros being under the ratio's floor.
    let fine = d.path().join("fine.fmu");
    archive(&fine, &[("modelDescription.xml", CONTENT), ("resources/zeros.bin", &zeros[..1 << 20])], false, false);
    let dest = d.path().join("fine");
    std::fs::create_dir_all(&dest).unwrap();
    unpack_within(&fine, &dest, &UnpackLimits::default()).unwrap();
    assert_eq!(std::fs::metadata(dest.join("resources/zeros.bin")).unwrap().len(), 1 << 20);
}

/// Regression (issue 16, item 12): an absolute entry ("/tmp/...") was
/// moved inside the unpack folder although the importer said it refused
/// absolute entries; it is refused now, and nothing is written.
#[test]
fn absolute_archive_entry_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let fmu = d.path().join("absolute.fmu");
    archive(&fmu, &[("modelDescription.xml", CONTENT), ("/tmp/tailhook-absolute-entry.txt", b"owned")], false, false);
    let dest = d.path().join("unpack");
    std::fs::create_dir_all(&dest).unwrap();
    let e = unpack_within(&fmu, &dest, &UnpackLimits::default()).unwrap_err().to_string();
    assert!(e.contains("absolute.fmu") && e.contains("outside the unpack folder"), "{e}");
    assert_eq!(std::fs::read_dir(&dest).unwrap().count(), 0, "an entry was written");
}

/// Regression (issue 16, item 5): a modelIdentifier of `../../x` made the
/// importer load a library outside the FMU. The standard makes it a C
/// identifier (it names the binary and prefixes the functions); anything
/// else is refused before a library is looked for.
#[test]
fn model_identifier_with_a_path_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let folder = build_c_fixture(&d.path().join("osc"), &[]);
    let xml = std::fs::read_to_string(folder.join("modelDescription.xml")).unwrap();
    let evil = xml.replace("modelIdentifier=\"damped_oscillator\"", "modelIdentifier=\"../../damped_oscillator\"");
    assert_ne!(evil, xml, "the fixture's modelIdentifier changed");
    std::fs::write(folder.join("modelDescription.xml"), evil).unwrap();
    let e = Fmu::open(&folder).unwrap_err().to_string();
    assert!(e.contains("\"../../damped_oscillator\" is not a C identifier"), "{e}");
}

/// Regression (issue 16, item 12): a library the loader refuses said only
/// "dlopen failed"; the loader's own reason is now part of the message.
#[test]
fn a_library_that_will_not_load_says_why() {
    let d = tempfile::tempdir().unwrap();
    let bad = d.path().join(format!("not_a_library.{}", std::env::consts::DLL_EXTENSION));
    std::fs::write(&bad, b"not a library").unwrap();
    let e = Fmu::open(&bad).unwrap_err().to_string();
    assert!(e.contains("not_a_library") && e.contains("dlopen failed: "), "{e}");
    assert!(e.len() > e.find("dlopen failed: ").unwrap() + 20, "no reason given: {e}");
}

/// Regression (issue 16, item 12): an error about a file inside an .fmu
/// named the temporary folder it had been unpacked into, deleted by the
/// time the user read it; it names the archive and the entry now.
#[test]
fn an_archive_without_a_model_description_names_the_archive() {
    let d = tempfile::tempdir().unwrap();
    let fmu = d.path().join("empty.fmu");
    archive(&fmu, &[("other.txt", b"x")], false, false);
    let e = Fmu::open(&fmu).unwrap_err().to_string();
    assert!(e.contains("empty.fmu") && e.contains("the archive's modelDescription.xml"), "{e}");
    assert!(!e.contains("tailhook-fmu-"), "names the temporary folder: {e}");
}
