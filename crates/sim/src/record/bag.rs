//! A rosbag2 folder on disk: `<name>/<name>_0.mcap` and `<name>/metadata.yaml`, written as
//! `<name>.partial/` and renamed when complete, so a folder under the final name is always a
//! whole bag. A run that fails keeps what it wrote under the `.partial` name.

use std::path::{Path, PathBuf};

use super::metadata::BagMetadata;
use super::RecordError;

/// The file rosbag2 reads a folder's description from.
pub const METADATA_FILE: &str = "metadata.yaml";

fn io_error(path: &Path, e: impl core::fmt::Display) -> RecordError {
    RecordError::Io {
        path: path.to_path_buf(),
        reason: e.to_string(),
    }
}

/// Where a bag is being written.
#[derive(Debug, Clone)]
pub struct BagFolder {
    /// The bag's final folder.
    pub path: PathBuf,
    /// The folder while it is written: `<path>.partial`.
    pub partial: PathBuf,
    /// The MCAP file's name inside the folder: `<folder name>_0.mcap`, as rosbag2 names it.
    pub file_name: String,
}

impl BagFolder {
    /// Start a bag at `path`: refuse a path that holds something other than a bag (an old bag
    /// there is replaced when this one is complete), clear a stale `.partial` and create it.
    pub fn create(path: &Path) -> Result<BagFolder, RecordError> {
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .filter(|n| !n.is_empty())
            .ok_or_else(|| RecordError::NotABag {
                path: path.to_path_buf(),
                reason: "a bag folder needs a UTF-8 name".into(),
            })?;
        check_replaceable(path)?;
        let partial = path.with_file_name(format!("{name}.partial"));
        if partial.exists() {
            std::fs::remove_dir_all(&partial).map_err(|e| io_error(&partial, e))?;
        }
        std::fs::create_dir(&partial).map_err(|e| io_error(&partial, e))?;
        Ok(BagFolder {
            path: path.to_path_buf(),
            partial,
            file_name: format!("{name}_0.mcap"),
        })
    }

    /// The MCAP file being written.
    pub fn storage_path(&self) -> PathBuf {
        self.partial.join(&self.file_name)
    }

    /// Write `metadata.yaml` into the partial folder.
    pub fn write_metadata(&self, metadata: &BagMetadata) -> Result<(), RecordError> {
        let path = self.partial.join(METADATA_FILE);
        std::fs::write(&path, metadata.to_yaml()).map_err(|e| io_error(&path, e))
    }

    /// Give the partial folder the bag's name, replacing an older bag there.
    pub fn complete(&self) -> Result<PathBuf, RecordError> {
        check_replaceable(&self.path)?;
        if self.path.exists() {
            std::fs::remove_dir_all(&self.path).map_err(|e| io_error(&self.path, e))?;
        }
        std::fs::rename(&self.partial, &self.path).map_err(|e| io_error(&self.path, e))?;
        Ok(self.path.clone())
    }
}

/// Ok if a bag can be written at `path`: nothing is there, or an empty folder, or a bag
/// folder (it has `metadata.yaml`), which the new bag replaces. For checking before a run.
pub fn check_replaceable(path: &Path) -> Result<(), RecordError> {
    if !path.exists() {
        return Ok(());
    }
    let refuse = |reason: &str| RecordError::NotABag {
        path: path.to_path_buf(),
        reason: reason.into(),
    };
    if !path.is_dir() {
        return Err(refuse(
            "exists and is not a folder (a recording is now a bag folder)",
        ));
    }
    let empty = std::fs::read_dir(path)
        .map_err(|e| io_error(path, e))?
        .next()
        .is_none();
    if empty || path.join(METADATA_FILE).is_file() {
        Ok(())
    } else {
        Err(refuse(
            "is a folder without metadata.yaml, not a bag; not replaced",
        ))
    }
}
