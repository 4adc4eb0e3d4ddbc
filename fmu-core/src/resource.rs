//! Turning `fmuResourceLocation` into a path, and reading the files a model's parameters name.
//!
//! # Reading a resource file
//!
//! [`read_resource`] is the one way a model reads a file: it requires a regular file (a
//! directory, a device such as `/dev/zero`, a FIFO or a socket is refused before it is opened,
//! so nothing blocks and nothing streams forever), opens it non-blocking, checks the opened file
//! again, and reads at most [`MAX_RESOURCE_BYTES`] (8 MiB) of it; a larger file, or one that is
//! not UTF-8, is an error naming the parameter and the path. The shipped resources are at most a
//! few hundred kB.
//!
//! # The resource location
//!
//! Hosts send the resource location in many spellings: `file:///abs/path` (fmpy, the `fmi`
//! crate), `file:/abs/path`, `file://localhost/abs/path`, with percent-encoded characters
//! (`%20`), with or without a trailing slash, and some send a plain absolute path. All of these
//! are accepted; a remote host, another scheme, a relative path or a bad escape is an error.

use std::ffi::OsString;
use std::io::Read;
use std::os::unix::ffi::OsStringExt;
use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
use std::path::{Path, PathBuf};

/// The largest resource file a model reads (8 MiB).
pub const MAX_RESOURCE_BYTES: u64 = 8 * 1024 * 1024;

/// A resource file read by [`read_resource`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ResourceText {
    /// The file's contents.
    pub text: String,
    /// How messages name it: `<param> '<file>' (<path>)`.
    pub source: String,
}

/// Reads the text file named by the string parameter `param` (value `file`, resolved by
/// [`resource_file`]), bounded as the [module documentation](self) says.
///
/// # Errors
/// A message naming the parameter and the path when the name does not resolve, the file is
/// missing or not a regular file, is larger than [`MAX_RESOURCE_BYTES`], cannot be read or is
/// not UTF-8.
pub fn read_resource(
    param: &str,
    file: &str,
    resources: Option<&Path>,
) -> Result<ResourceText, String> {
    let path = resource_file(param, file, resources)?;
    let source = format!("{param} '{file}' ({})", path.display());
    let text = read_bounded(&path).map_err(|e| format!("cannot read {source}: {e}"))?;
    Ok(ResourceText { text, source })
}

/// What kind of file system object `t` is, for messages.
fn kind_of(t: std::fs::FileType) -> &'static str {
    if t.is_dir() {
        "a directory"
    } else if t.is_fifo() {
        "a FIFO"
    } else if t.is_socket() {
        "a socket"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else {
        "not a regular file"
    }
}

/// Checks that `meta` is a regular file within the size limit.
fn check_regular(meta: &std::fs::Metadata) -> Result<(), String> {
    if !meta.is_file() {
        return Err(format!(
            "it is {}; a resource must be a regular file",
            kind_of(meta.file_type())
        ));
    }
    if meta.len() > MAX_RESOURCE_BYTES {
        return Err(format!(
            "it has {} bytes; resource files are limited to {MAX_RESOURCE_BYTES} bytes (8 MiB)",
            meta.len()
        ));
    }
    Ok(())
}

/// Reads a regular file of at most [`MAX_RESOURCE_BYTES`] as UTF-8 text.
fn read_bounded(path: &Path) -> Result<String, String> {
    // The type is checked before opening: opening a FIFO for reading would block until a
    // writer appears.
    check_regular(&std::fs::metadata(path).map_err(|e| e.to_string())?)?;
    // Non-blocking, in case the path was replaced by a FIFO after the check; then the opened
    // file is checked again (that check cannot race).
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
        .map_err(|e| e.to_string())?;
    check_regular(&file.metadata().map_err(|e| e.to_string())?)?;
    let mut bytes = Vec::new();
    // One byte more than the limit tells a file that grew since the check.
    file.take(MAX_RESOURCE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > MAX_RESOURCE_BYTES {
        return Err(format!(
            "it grew beyond {MAX_RESOURCE_BYTES} bytes (8 MiB) while being read"
        ));
    }
    String::from_utf8(bytes).map_err(|e| format!("it is not UTF-8 text ({e})"))
}

/// Where the file named by the string parameter `param` (value `file`) is: `file` itself when
/// absolute, else inside the resources folder `resources`; an empty name, or a relative one
/// when the host gave no resource location, is an error naming the parameter.
pub fn resource_file(param: &str, file: &str, resources: Option<&Path>) -> Result<PathBuf, String> {
    if file.trim().is_empty() {
        return Err(format!("{param} is empty"));
    }
    let path = Path::new(file);
    if path.is_absolute() {
        return Ok(path.to_owned());
    }
    match resources {
        Some(dir) => Ok(dir.join(path)),
        None => Err(format!(
            "{param} '{file}' is relative to the FMU's resources folder, but the host gave no \
             resource location"
        )),
    }
}

/// Parses a resource location URI into a local directory path (without trailing slash).
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let uri = uri.trim();
    if uri.is_empty() {
        return Err("the resource location is empty".into());
    }
    let path = if let Some(rest) = strip_prefix_ignore_case(uri, "file:") {
        if let Some(after) = rest.strip_prefix("//") {
            // file://authority/path
            let slash = after.find('/').unwrap_or(after.len());
            let (authority, path) = after.split_at(slash);
            if !(authority.is_empty() || authority.eq_ignore_ascii_case("localhost")) {
                return Err(format!(
                    "the resource location '{uri}' names the remote host '{authority}'; only local files are supported"
                ));
            }
            path
        } else {
            rest
        }
    } else if uri.starts_with('/') {
        uri
    } else {
        return Err(format!(
            "the resource location '{uri}' is neither a file: URI nor an absolute path"
        ));
    };
    if !path.starts_with('/') {
        return Err(format!(
            "the resource location '{uri}' does not hold an absolute path"
        ));
    }
    let bytes = percent_decode(path).map_err(|e| format!("the resource location '{uri}': {e}"))?;
    if bytes.contains(&0) {
        return Err(format!(
            "the resource location '{uri}' contains a NUL character"
        ));
    }
    let mut bytes = bytes;
    while bytes.len() > 1 && bytes.last() == Some(&b'/') {
        bytes.pop();
    }
    Ok(PathBuf::from(OsString::from_vec(bytes)))
}

fn strip_prefix_ignore_case<'a>(s: &'a str, prefix: &str) -> Option<&'a str> {
    let head = s.get(..prefix.len())?;
    head.eq_ignore_ascii_case(prefix)
        .then(|| &s[prefix.len()..])
}

fn percent_decode(s: &str) -> Result<Vec<u8>, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b.get(i + 1..i + 3).ok_or("a '%' escape is cut short")?;
            let text = std::str::from_utf8(hex).map_err(|_| "a '%' escape is not hexadecimal")?;
            let v = u8::from_str_radix(text, 16)
                .map_err(|_| format!("'%{text}' is not a valid escape"))?;
            out.push(v);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_file_resolves_or_names_the_parameter() {
        let dir = Path::new("/res");
        assert_eq!(
            resource_file("f", "a.csv", Some(dir)).unwrap(),
            Path::new("/res/a.csv")
        );
        assert_eq!(
            resource_file("f", "/x/a.csv", None).unwrap(),
            Path::new("/x/a.csv")
        );
        assert_eq!(
            resource_file("f", " ", Some(dir)).unwrap_err(),
            "f is empty"
        );
        assert!(resource_file("f", "a.csv", None)
            .unwrap_err()
            .contains("f 'a.csv' is relative"));
    }

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("fmu-core-resource-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn read_resource_reads_a_regular_file() {
        let dir = scratch("regular");
        std::fs::write(dir.join("t.csv"), "t,y\n0,1\n").unwrap();
        let r = read_resource("table_file", "t.csv", Some(&dir)).unwrap();
        assert_eq!(r.text, "t,y\n0,1\n");
        assert_eq!(
            r.source,
            format!("table_file 't.csv' ({})", dir.join("t.csv").display())
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// Devices, FIFOs, directories, oversized and non-UTF-8 files are refused with a message
    /// naming the parameter and saying why, without blocking or reading without end.
    #[test]
    fn read_resource_refuses_what_is_not_a_bounded_regular_file() {
        let dir = scratch("refused");
        let fifo = dir.join("fifo");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        assert!(made.is_ok_and(|s| s.success()), "mkfifo {}", fifo.display());
        let big = dir.join("big.csv");
        let f = std::fs::File::create(&big).unwrap();
        f.set_len(MAX_RESOURCE_BYTES + 1).unwrap();
        std::fs::write(dir.join("latin1.csv"), [0x74u8, 0xe9, 0x0a]).unwrap();
        let exactly = dir.join("exactly.csv");
        std::fs::File::create(&exactly)
            .unwrap()
            .set_len(MAX_RESOURCE_BYTES)
            .unwrap();
        for (file, why) in [
            ("/dev/zero", "a character device"),
            ("/dev/urandom", "a character device"),
            ("fifo", "a FIFO"),
            (".", "a directory"),
            ("big.csv", "limited to 8388608 bytes"),
            ("latin1.csv", "not UTF-8"),
            ("missing.csv", "No such file"),
        ] {
            let e = read_resource("weights_file", file, Some(&dir)).unwrap_err();
            assert!(
                e.starts_with(&format!("cannot read weights_file '{file}'")) && e.contains(why),
                "{file}: {e}"
            );
        }
        // The limit itself is allowed (zeros are valid UTF-8).
        assert_eq!(
            read_resource("f", "exactly.csv", Some(&dir))
                .unwrap()
                .text
                .len() as u64,
            MAX_RESOURCE_BYTES
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn spellings_of_a_local_path() {
        for uri in [
            "file:///tmp/fmu/resources",
            "file:///tmp/fmu/resources/",
            "file:/tmp/fmu/resources",
            "file://localhost/tmp/fmu/resources",
            "FILE://LOCALHOST/tmp/fmu/resources//",
            "/tmp/fmu/resources",
            " file:///tmp/fmu/resources ",
        ] {
            assert_eq!(
                resource_path(uri).unwrap(),
                PathBuf::from("/tmp/fmu/resources"),
                "{uri}"
            );
        }
    }

    #[test]
    fn percent_encoding() {
        assert_eq!(
            resource_path("file:///tmp/my%20fmu/r%C3%A9sources").unwrap(),
            PathBuf::from("/tmp/my fmu/résources")
        );
        assert_eq!(resource_path("file:///").unwrap(), PathBuf::from("/"));
    }

    #[test]
    fn rejected() {
        for uri in [
            "",
            "http://example.invalid/x",
            "file://server/share",
            "relative/path",
            "file:relative",
            "file:///bad%2",
            "file:///bad%zz",
            "file:///nul%00byte",
        ] {
            assert!(resource_path(uri).is_err(), "{uri}");
        }
    }
}
