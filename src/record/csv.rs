//! CSV tables: a header row of unit-named columns, then one row per record.

use std::io::Write;
use std::path::Path;

use crate::error::{Error, Result};
use crate::manoeuvre::Sample;

/// Write `contents` to `path` atomically (temporary file in the same directory, then rename).
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir)
        .map_err(|e| Error::io(format!("creating {}", dir.display()), e))?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    let write = || -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    };
    write().map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::io(format!("writing {}", path.display()), e)
    })
}

pub const TRACK_HEADER: &str =
    "t_s,x_m,y_m,heading_deg,u_m_s,v_m_s,r_deg_s,speed_kn,rudder_deg,rudder_order_deg,rpm,squat_m";

/// The track as CSV text.
pub fn track_csv(track: &[Sample]) -> String {
    let mut s = String::with_capacity(80 * (track.len() + 1));
    s.push_str(TRACK_HEADER);
    s.push('\n');
    for p in track {
        s.push_str(&format!(
            "{:.3},{:.3},{:.3},{:.4},{:.5},{:.5},{:.5},{:.4},{:.3},{:.3},{:.3},{:.4}\n",
            p.t_s,
            p.x_m,
            p.y_m,
            p.heading_deg,
            p.u_m_s,
            p.v_m_s,
            p.r_deg_s,
            p.speed_kn,
            p.rudder_deg,
            p.rudder_order_deg,
            p.rpm,
            p.squat_m
        ));
    }
    s
}

pub fn write_track(path: &Path, track: &[Sample]) -> Result<()> {
    write_atomic(path, track_csv(track).as_bytes())
}
