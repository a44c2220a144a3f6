#include "cluster/tls.hpp"

#include <caf/actor_system_config.hpp>
#include <caf/openssl/manager.hpp>

#include <fstream>
#include <stdexcept>
#include <string>

namespace hemuro::cluster {

namespace {

constexpr std::uintmax_t max_pem = 1 << 20;

std::filesystem::path checked(const std::filesystem::path& dir, const char* name, const char* what) {
  const auto file = dir / name;
  const auto fail = [&](const std::string& why) {
    return std::invalid_argument("--tls " + dir.string() + ": " + file.string() + ": " + why + " (a node needs " +
                                 "ca.pem, cert.pem and key.pem: see docs/distributed.md)");
  };
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw fail(std::string{"no such file: "} + what);
  if (!std::filesystem::is_regular_file(file, ec)) throw fail("not a regular file");
  if (std::filesystem::file_size(file, ec) > max_pem) throw fail("larger than 1 MiB: not a PEM file of a node");
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) throw fail("cannot be read");
  if (text.find("-----BEGIN ") == std::string::npos) throw fail("not a PEM file");
  return std::filesystem::absolute(file);
}

} // namespace

TlsFiles tls_files(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw std::invalid_argument("--tls " + dir.string() + ": not a folder (it holds ca.pem, cert.pem and key.pem)");
  TlsFiles f;
  f.ca = checked(dir, "ca.pem", "the certificate authority's certificate");
  f.cert = checked(dir, "cert.pem", "this node's certificate");
  f.key = checked(dir, "key.pem", "this node's private key");
  return f;
}

void configure_tls(caf::actor_system_config& cfg, const TlsFiles& files) {
  cfg.load<caf::openssl::manager>();
  cfg.openssl_cafile = files.ca.string();
  cfg.openssl_certificate = files.cert.string();
  cfg.openssl_key = files.key.string();
}

} // namespace hemuro::cluster
