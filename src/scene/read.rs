//! Reading a text file the user names (scene, CSV), with a size limit, so that a wrong
//! path such as `/dev/zero` gives a message instead of filling memory, and with invalid
//! UTF-8 placed by line and byte.

use std::io::Read as _;
use std::path::Path;

/// Largest scene or data file read, bytes (64 MiB: the largest shipped file is a few kB;
/// a measured speed history at 1 kHz for an hour is about 40 MB).
pub const MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;

/// The text of the file at `path`.
///
/// # Errors
/// A message (without the path, which the caller places): the file cannot be opened or
/// read, is larger than [`MAX_FILE_BYTES`], or is not UTF-8 (with the line and byte of the
/// first bad byte).
pub fn read_text(path: &Path) -> Result<String, String> {
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(format!(
            "larger than {} MiB, the most read from one file (is it the right file?)",
            MAX_FILE_BYTES / (1024 * 1024)
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        let bytes = e.as_bytes();
        let at = e.utf8_error().valid_up_to();
        let before = bytes.get(..at).unwrap_or_default();
        let line = before.split(|&b| b == b'\n').count();
        let line_start = before.iter().rposition(|&b| b == b'\n').map_or(0, |p| p + 1);
        format!(
            "not UTF-8 text: line {line}, byte {} of the line (byte {} of the file) is not valid UTF-8",
            at - line_start + 1,
            at + 1
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str, bytes: &[u8]) -> std::path::PathBuf {
        let p = std::env::temp_dir().join(format!("tracksteer-read-{}-{name}", std::process::id()));
        std::fs::write(&p, bytes).ok();
        p
    }

    #[test]
    fn bad_utf8_is_placed_by_line_and_byte() {
        let p = scratch("utf8", b"name = \"x\"\n[soil]\na = \"6\xff5 psi\"\n");
        let e = read_text(&p).err().unwrap_or_default();
        assert!(e.contains("line 3, byte 7 of the line"), "{e}");
        std::fs::remove_file(p).ok();
    }

    #[test]
    fn endless_file_is_refused() {
        if Path::new("/dev/zero").exists() {
            let e = read_text(Path::new("/dev/zero")).err().unwrap_or_default();
            assert!(e.contains("64 MiB"), "{e}");
        }
    }

    #[test]
    fn text_reads_back() {
        let p = scratch("ok", "a = 1\n# é\n".as_bytes());
        assert_eq!(read_text(&p).ok().as_deref(), Some("a = 1\n# é\n"));
        std::fs::remove_file(p).ok();
    }
}
