// DDS Security support of transport/participant.h: the start-up checks of the PKI files
// (OpenSSL, the library Fast DDS's builtin plugins use too) and the participant properties.
#include <fastrtps/config.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "transport/participant.h"

namespace coopnav::transport {
namespace {

template <typename T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using BioPtr = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using StorePtr = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

std::string OpenSslError() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "";
  char buf[256];
  ERR_error_string_n(code, buf, sizeof(buf));
  return std::string(" (") + buf + ")";
}

std::string AsnTime(const ASN1_TIME* t) {
  BioPtr bio(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(bio.get(), t);
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

// "<key> <path>: <problem>" for every error, so the user knows which setting points where.
std::string Problem(const char* key, const std::string& path, const std::string& what) {
  return std::string("dds.security.") + key + " " + path + ": " + what;
}

std::string CheckReadable(const char* key, const std::string& path) {
  if (path.empty()) return std::string("dds.security.") + key + ": no file given";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Problem(key, path, "does not exist");
  FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return Problem(key, path, "cannot be read");
  std::fclose(f);
  return "";
}

X509Ptr ReadCertificate(const char* key, const std::string& path, std::string* error) {
  *error = CheckReadable(key, path);
  if (!error->empty()) return nullptr;
  BioPtr bio(BIO_new_file(path.c_str(), "r"));
  X509Ptr cert(bio ? PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!cert) *error = Problem(key, path, "is not a PEM certificate" + OpenSslError());
  return cert;
}

// Verifies an S/MIME signed document against the CA, as the Access-Permissions plugin will.
std::string CheckSigned(const char* key, const std::string& path, X509* ca,
                        const std::string& ca_path) {
  if (std::string e = CheckReadable(key, path); !e.empty()) return e;
  BioPtr in(BIO_new_file(path.c_str(), "r"));
  BIO* content_raw = nullptr;
  Pkcs7Ptr p7(in ? SMIME_read_PKCS7(in.get(), &content_raw) : nullptr);
  BioPtr content(content_raw);
  if (!p7) return Problem(key, path, "is not an S/MIME signed document" + OpenSslError());
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  // Same purpose check as the plugin: any (the CA signs these documents itself).
  X509_STORE_set_purpose(store.get(), X509_PURPOSE_ANY);
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1) {
    return Problem(key, path, "is not signed by the permissions CA " + ca_path + OpenSslError());
  }
  return "";
}

}  // namespace

std::string CheckSecurityFiles(const SecurityOptions& s) {
#if !HAVE_SECURITY
  (void)s;
  return "dds.security.enabled is true but this Fast DDS build has no security plugins "
         "(built without -DSECURITY=ON)";
#else
  std::string error;
  X509Ptr ca = ReadCertificate("identity_ca", s.identity_ca, &error);
  if (!ca) return error;
  X509Ptr cert = ReadCertificate("certificate", s.certificate, &error);
  if (!cert) return error;
  if (X509_cmp_current_time(X509_get0_notBefore(cert.get())) >= 0) {
    return Problem("certificate", s.certificate,
                   "is not valid yet (not before " + AsnTime(X509_get0_notBefore(cert.get())) + ")");
  }
  if (X509_cmp_current_time(X509_get0_notAfter(cert.get())) <= 0) {
    return Problem("certificate", s.certificate,
                   "has expired (not after " + AsnTime(X509_get0_notAfter(cert.get())) + ")");
  }
  {
    StorePtr store(X509_STORE_new());
    X509_STORE_add_cert(store.get(), ca.get());
    StoreCtxPtr ctx(X509_STORE_CTX_new());
    X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
    if (X509_verify_cert(ctx.get()) != 1) {
      const int code = X509_STORE_CTX_get_error(ctx.get());
      ERR_clear_error();
      return Problem("certificate", s.certificate,
                     "is not signed by the identity CA " + s.identity_ca + " (" +
                         X509_verify_cert_error_string(code) + ")");
    }
  }
  if (error = CheckReadable("private_key", s.private_key); !error.empty()) return error;
  {
    BioPtr bio(BIO_new_file(s.private_key.c_str(), "r"));
    KeyPtr key(bio ? PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr) : nullptr);
    if (!key) {
      return Problem("private_key", s.private_key,
                     "is not an unencrypted PEM private key" + OpenSslError());
    }
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      return Problem("private_key", s.private_key, "does not match certificate " + s.certificate);
    }
  }
  X509Ptr permissions_ca = ReadCertificate("permissions_ca", s.permissions_ca, &error);
  if (!permissions_ca) return error;
  if (error = CheckSigned("governance", s.governance, permissions_ca.get(), s.permissions_ca);
      !error.empty()) {
    return error;
  }
  return CheckSigned("permissions", s.permissions, permissions_ca.get(), s.permissions_ca);
#endif
}

std::vector<std::pair<std::string, std::string>> SecurityProperties(const SecurityOptions& s) {
  const auto file = [](const std::string& path) {
    return "file://" + std::filesystem::absolute(path).lexically_normal().string();
  };
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", file(s.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", file(s.certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", file(s.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", file(s.permissions_ca)},
      {"dds.sec.access.builtin.Access-Permissions.governance", file(s.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", file(s.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

}  // namespace coopnav::transport
