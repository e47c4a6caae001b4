#pragma once
// SHA-256 (FIPS 180-4) of bytes and files: the case file's fingerprint in run.json and the report.
#include <filesystem>
#include <string>
#include <string_view>

namespace vca::report {

/// Lower-case hex digest (64 characters) of @p bytes.
std::string sha256_hex(std::string_view bytes);
/// Digest of a file's bytes; throws vca::common::InputError naming the file if it cannot be read.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace vca::report
