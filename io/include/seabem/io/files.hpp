// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Whole-file reads and atomic writes: a written file appears complete or not at all (temporary
/// file path.tmp.<pid>, then a rename), so a failed or interrupted run never leaves a half-written
/// output.
#include <filesystem>
#include <string>
#include <string_view>

namespace seabem::io {

/// Writes text to path atomically; creates the parent folder. Throws seabem::Error on failure.
void atomic_write(const std::filesystem::path& path, const std::string& text);

/// Renames a finished temporary file onto path (removing the temporary on failure). Throws
/// seabem::Error when the rename fails.
void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& path);

/// The temporary name atomic writes use for path: path.tmp.<pid>.
std::filesystem::path temporary_path(const std::filesystem::path& path);

/// The bytes of a file. Throws seabem::InputError naming the file when it cannot be read.
std::string read_file(const std::filesystem::path& path);

/// A checksum of bytes, the same on every machine and build: 64-bit FNV-1a (Fowler, Noll and Vo)
/// as 16 lower-case hex digits. Detects edits and damage, not tampering (it is not cryptographic).
std::string content_hash(std::string_view bytes);

}  // namespace seabem::io
