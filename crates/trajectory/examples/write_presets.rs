//! Regenerate the shipped preset waypoint files from their generators:
//! `cargo run -p trajectory --example write_presets` (from the workspace root).

use std::path::Path;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    for preset in trajectory::PRESETS {
        let text = (preset.generate)()?;
        let path = root.join(preset.file);
        std::fs::write(&path, text)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
