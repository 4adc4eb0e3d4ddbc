//! Turning `fmuResourceLocation` into a path.
//!
//! Hosts send the resource location in many spellings: `file:///abs/path` (fmpy, the `fmi`
//! crate), `file:/abs/path`, `file://localhost/abs/path`, with percent-encoded characters
//! (`%20`), with or without a trailing slash, and some send a plain absolute path. All of these
//! are accepted; a remote host, another scheme, a relative path or a bad escape is an error.

use std::ffi::OsString;
use std::os::unix::ffi::OsStringExt;
use std::path::{Path, PathBuf};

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
