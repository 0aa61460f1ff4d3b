#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace fitgrasp::server {

/// Incremental SHA-256 (OpenSSL's EVP), for the checksums of loaded models. Not thread-safe.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void Update(std::string_view bytes);
  /// The digest of everything added, as 64 lower-case hex digits. Ends the hash: call once.
  std::string HexDigest();

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

/// SHA-256 of `bytes`, 64 lower-case hex digits.
std::string Sha256Hex(std::string_view bytes);

}  // namespace fitgrasp::server
