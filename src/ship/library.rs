//! The bundled ships, embedded in the binary from `src/ship/library/*.toml`, and the loader
//! that takes either a bundled name or a path to a user's ship file.

use std::path::Path;
use std::sync::Arc;

use super::model::Ship;
use super::spec::ShipFile;
use crate::error::InputError;

/// (name, file text) of every bundled ship.
pub const BUNDLED: [(&str, &str); 3] = [
    ("thesis", include_str!("library/thesis.toml")),
    ("mariner", include_str!("library/mariner.toml")),
    ("kvlcc2", include_str!("library/kvlcc2.toml")),
];

/// The text of a bundled ship file.
pub fn bundled_text(name: &str) -> Option<&'static str> {
    BUNDLED.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// Names of the bundled ships.
pub fn names() -> Vec<&'static str> {
    BUNDLED.iter().map(|(n, _)| *n).collect()
}

/// Load a ship by bundled name, or from a TOML file if `name_or_path` is not a bundled name.
pub fn load(name_or_path: &str) -> Result<Arc<Ship>, InputError> {
    if let Some(text) = bundled_text(name_or_path) {
        let source = format!("bundled ship '{name_or_path}'");
        let file = ShipFile::parse(text, &source)?;
        return Ok(Arc::new(Ship::from_file(file, &source)?));
    }
    let path = Path::new(name_or_path);
    let text = std::fs::read_to_string(path).map_err(|e| {
        InputError::new(
            name_or_path,
            "",
            format!(
                "is neither a bundled ship ({}) nor a readable file: {e}",
                names().join(", ")
            ),
            "give a bundled name (`narrows ships` lists them) or the path of a ship TOML file",
        )
    })?;
    let file = ShipFile::parse(&text, name_or_path)?;
    Ok(Arc::new(Ship::from_file(file, name_or_path)?))
}
