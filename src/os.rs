//! Plain wording for the operating system's errors: "no such file or
//! directory", not Rust's `No such file or directory (os error 2)` nor
//! `stream did not contain valid UTF-8`.
//!
//! Owns: the sentence for each kind of I/O error a user can cause (a
//! missing or unreadable file, a read-only place, a full disk, a file name
//! with a NUL). It must not decide what to do about the error, and depends
//! on no other layer.

use std::io::{Error, ErrorKind};

/// What went wrong, in words a student can act on.
pub fn describe(e: &Error) -> String {
    let said = match e.kind() {
        ErrorKind::NotFound => "no such file or directory",
        ErrorKind::PermissionDenied => "permission denied",
        ErrorKind::AlreadyExists => "it already exists",
        ErrorKind::IsADirectory => "it is a directory",
        ErrorKind::NotADirectory => "a part of the path is not a directory",
        ErrorKind::DirectoryNotEmpty => "the directory is not empty",
        ErrorKind::ReadOnlyFilesystem => "the file system is read-only",
        ErrorKind::StorageFull => "no space left on the device",
        ErrorKind::QuotaExceeded => "the disk quota is exceeded",
        ErrorKind::FileTooLarge => "the file is too large",
        ErrorKind::InvalidFilename => "the file name is not valid",
        ErrorKind::CrossesDevices => "it cannot be moved to another device",
        ErrorKind::InvalidData => "not UTF-8 text",
        ErrorKind::InvalidInput if e.to_string().contains("NUL") => {
            "the file name contains a NUL character"
        }
        _ => return without_os_code(&e.to_string()),
    };
    said.to_string()
}

/// `Broken pipe (os error 32)` → `broken pipe`.
fn without_os_code(text: &str) -> String {
    let text = match text.rfind(" (os error ") {
        Some(at) if text.ends_with(')') => &text[..at],
        _ => text,
    };
    let mut chars = text.chars();
    match chars.next() {
        Some(first) => first.to_lowercase().chain(chars).collect(),
        None => "an input/output error".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_are_worded_without_rust_or_os_codes() {
        let missing = std::fs::read("/nonexistent/odelab-test-file").unwrap_err();
        assert_eq!(describe(&missing), "no such file or directory");
        let not_utf8 =
            String::from_utf8(vec![0xff]).map_err(|e| Error::new(ErrorKind::InvalidData, e));
        assert_eq!(describe(&not_utf8.unwrap_err()), "not UTF-8 text");
        let nul = std::fs::File::create("a\0b").unwrap_err();
        assert_eq!(describe(&nul), "the file name contains a NUL character");
        assert_eq!(without_os_code("Broken pipe (os error 32)"), "broken pipe");
        assert_eq!(without_os_code("Something (odd)"), "something (odd)");
    }
}
