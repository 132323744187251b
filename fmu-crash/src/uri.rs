//! `fmuResourceLocation` (a `file:` URI, RFC 8089) as a path of the platform crash.fmu runs on.
//!
//! The URI's path is percent-decoded to bytes. On Unix those bytes are the path (any bytes but
//! NUL). On Windows they must be UTF-8, a drive letter loses the `/` before it
//! (`file:///C:/x` is `C:\x`) and a host other than `localhost` names a UNC share
//! (`file://server/share/x` is `\\server\share\x`).

use std::path::PathBuf;

/// The folder `uri` names, or an error that quotes it.
pub fn path_of(uri: &str) -> Result<PathBuf, String> {
    let refuse = |why: &str| format!("fmuResourceLocation = {uri:?} {why}");
    let rest = match uri.get(..5) {
        Some(scheme) if scheme.eq_ignore_ascii_case("file:") => &uri[5..],
        _ => return Err(refuse("is not a file: URI")),
    };
    // `file://HOST/PATH` or `file:/PATH` (the authority is optional).
    let (host, path) = match rest.strip_prefix("//") {
        Some(r) => {
            let end = r.find('/').unwrap_or(r.len());
            (&r[..end], &r[end..])
        }
        None => ("", rest),
    };
    if !path.starts_with('/') {
        return Err(refuse(
            "has no absolute path (file:///FOLDER or file:/FOLDER)",
        ));
    }
    let host = (!host.is_empty() && !host.eq_ignore_ascii_case("localhost")).then_some(host);
    let bytes = percent_decode(path);
    if bytes.contains(&0) {
        return Err(refuse("holds a NUL byte (%00)"));
    }
    native(host, bytes).map_err(|why| refuse(&why))
}

/// The bytes of `s` with each `%XX` (two hexadecimal digits) replaced by its byte; a `%` not
/// followed by two hexadecimal digits stays as it is.
fn percent_decode(s: &str) -> Vec<u8> {
    let bytes = s.as_bytes();
    let hex = |b: u8| (b as char).to_digit(16).map(|d| d as u8);
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            if let (Some(hi), Some(lo)) = (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                out.push(hi << 4 | lo);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    out
}

#[cfg(unix)]
fn native(host: Option<&str>, path: Vec<u8>) -> Result<PathBuf, String> {
    use std::os::unix::ffi::OsStringExt;
    if let Some(host) = host {
        return Err(format!(
            "names the host {host:?}: crash.fmu reads its resources from a local folder \
             (file:///FOLDER or file://localhost/FOLDER)"
        ));
    }
    Ok(PathBuf::from(std::ffi::OsString::from_vec(path)))
}

#[cfg(windows)]
fn native(host: Option<&str>, path: Vec<u8>) -> Result<PathBuf, String> {
    let path = String::from_utf8(path).map_err(|_| {
        "is not UTF-8 after percent-decoding (Windows paths are Unicode)".to_string()
    })?;
    Ok(PathBuf::from(windows_path(host, &path)))
}

/// The Windows path of a decoded URI path (which starts with `/`): `/C:/x` is `C:\x` (also the
/// older `/C|/x`), with a host `\\host\x`, else `\x` (the current drive's root).
#[cfg(any(windows, test))]
fn windows_path(host: Option<&str>, path: &str) -> String {
    let b = path.as_bytes();
    let drive = b.len() >= 3
        && b[1].is_ascii_alphabetic()
        && matches!(b[2], b':' | b'|')
        && (b.len() == 3 || b[3] == b'/');
    let body = match (host, drive) {
        (Some(host), _) => format!("//{host}{path}"),
        (None, true) => format!("{}:{}", &path[1..2], &path[3..]),
        (None, false) => path.to_string(),
    };
    let mut out = body.replace('/', "\\");
    if drive && host.is_none() && out.len() == 2 {
        out.push('\\'); // `file:///C:` is the drive's root
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unix_paths_are_the_decoded_bytes() {
        #[cfg(unix)]
        for (uri, path) in [
            ("file:///tmp/crash/resources", "/tmp/crash/resources"),
            ("file://localhost/tmp/a%20b", "/tmp/a b"),
            ("FILE:/tmp/x", "/tmp/x"),
            ("file:///tmp/100%", "/tmp/100%"),
            ("file:///tmp/%e2%82%ac", "/tmp/\u{20ac}"),
        ] {
            assert_eq!(path_of(uri).unwrap(), PathBuf::from(path), "{uri}");
        }
    }

    #[test]
    fn windows_paths_drop_the_slash_before_the_drive() {
        for (host, path, win) in [
            (None, "/C:/Users/a b/resources", r"C:\Users\a b\resources"),
            (None, "/c|/x", r"c:\x"),
            (None, "/C:", r"C:\"),
            (None, "/C:/", r"C:\"),
            (None, "/tmp/x", r"\tmp\x"),
            (None, "/Cx/y", r"\Cx\y"),
            (Some("server"), "/share/r", r"\\server\share\r"),
        ] {
            assert_eq!(windows_path(host, path), win, "{host:?} {path}");
        }
    }

    #[test]
    fn what_is_no_local_file_uri_is_refused_with_the_uri() {
        for (uri, why) in [
            ("http://x/y", "is not a file: URI"),
            ("C:\\x", "is not a file: URI"),
            ("file:relative/x", "has no absolute path"),
            ("file://", "has no absolute path"),
            ("file:///a%00b", "NUL"),
        ] {
            let e = path_of(uri).unwrap_err();
            assert!(
                e.contains(why) && e.contains(&format!("{uri:?}")),
                "{uri}: {e}"
            );
        }
        #[cfg(unix)]
        {
            let e = path_of("file://server/share").unwrap_err();
            assert!(e.contains("\"server\""), "{e}");
        }
    }
}
