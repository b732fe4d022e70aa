#include "escort/wire/security.hpp"

#include <fastrtps/rtps/attributes/PropertyPolicy.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/objects.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutConsumer.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <set>

namespace escort::wire {

namespace fs = std::filesystem;

namespace {

template <auto Free>
struct Deleter {
  template <typename T>
  void operator()(T* p) const {
    Free(p);
  }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO_free_all>>;
using Cert = std::unique_ptr<X509, Deleter<X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE_free>>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7_free>>;
using Name = std::unique_ptr<X509_NAME, Deleter<X509_NAME_free>>;

[[noreturn]] void fail(const fs::path& file, const std::string& reason) {
  throw SecurityError("security: " + file.string() + ": " + reason);
}

std::string sslError() {
  const unsigned long e = ERR_get_error();
  ERR_clear_error();
  if (e == 0) return "not PEM";
  char buf[256];
  ERR_error_string_n(e, buf, sizeof buf);
  return buf;
}

Bio open(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) fail(file, "missing (escort-pki init DIR makes it)");
  if (::access(file.c_str(), R_OK) != 0) fail(file, std::string("unreadable (") + std::strerror(errno) + ")");
  Bio in(BIO_new_file(file.c_str(), "r"));
  if (!in) fail(file, "cannot open (" + sslError() + ")");
  return in;
}

Cert loadCert(const fs::path& file) {
  auto in = open(file);
  Cert c(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  if (!c) fail(file, "not a PEM certificate (" + sslError() + ")");
  return c;
}

Store storeOf(const fs::path& ca_file) {
  auto ca = loadCert(ca_file);
  Store s(X509_STORE_new());
  if (!s || X509_STORE_add_cert(s.get(), ca.get()) != 1) fail(ca_file, "cannot use as a CA (" + sslError() + ")");
  return s;
}

// openssl verify's semantics: the chain to the CA, the dates (now), the signatures.
void verifyCert(X509* cert, const fs::path& file, const fs::path& ca_file) {
  auto store = storeOf(ca_file);
  StoreCtx ctx(X509_STORE_CTX_new());
  if (!ctx || X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr) != 1) fail(file, "cannot verify");
  if (X509_verify_cert(ctx.get()) == 1) return;
  const int err = X509_STORE_CTX_get_error(ctx.get());
  const std::string why = X509_verify_cert_error_string(err);
  if (err == X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY || err == X509_V_ERR_CERT_SIGNATURE_FAILURE ||
      err == X509_V_ERR_DEPTH_ZERO_SELF_SIGNED_CERT || err == X509_V_ERR_UNABLE_TO_VERIFY_LEAF_SIGNATURE)
    fail(file, "not signed by the mission CA " + ca_file.string() + " (" + why + ")");
  fail(file, why + " (checked against " + ca_file.string() + ")");
}

void checkKey(X509* cert, const SecurityFiles& f) {
  auto in = open(f.private_key);
  Key key(PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr));
  if (!key) fail(f.private_key, "not an unencrypted PEM private key (" + sslError() + ")");
  if (X509_check_private_key(cert, key.get()) != 1) fail(f.private_key, "is not the key of " + f.certificate.string());
}

// What Fast DDS's Access-Permissions plugin does with a signed document: S/MIME, signed by the CA.
void verifySigned(const fs::path& file, const fs::path& ca_file) {
  auto store = storeOf(ca_file);
  auto in = open(file);
  BIO* content = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content));
  Bio content_owner(content);
  if (!p7) fail(file, "not an S/MIME document (" + sslError() + ")");
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1)
    fail(file, "not signed by the permissions CA " + ca_file.string() + " (" + sslError() + ")");
}

// The 6 bytes Fast DDS's PKI-DH puts first in the GUID prefix of a participant whose
// certificate has subject @p name (PKIDH.cpp, adjust_participant_key).
std::array<unsigned char, 6> prefixOf(X509_NAME* name) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  std::array<unsigned char, 6> p{};
  if (X509_NAME_digest(name, EVP_sha256(), md, &n) != 1 || n < 6) return p;
  p[0] = static_cast<unsigned char>(0x80 | (md[0] >> 1));
  for (int i = 1; i < 6; ++i) p[i] = static_cast<unsigned char>((md[i - 1] << 7) | (md[i] >> 1));
  return p;
}

// The subject of identity @p cn: @p own's subject with its CN replaced (escort-pki gives every
// identity the same subject but for the CN), so that its DER, and so its hash, is the one that
// identity's certificate carries.
Name subjectOf(X509_NAME* own, const std::string& cn) {
  Name n(X509_NAME_dup(own));
  const int at = n ? X509_NAME_get_index_by_NID(n.get(), NID_commonName, -1) : -1;
  if (at < 0) return nullptr;
  const int type = ASN1_STRING_type(X509_NAME_ENTRY_get_data(X509_NAME_get_entry(n.get(), at)));
  X509_NAME_ENTRY_free(X509_NAME_delete_entry(n.get(), at));
  if (X509_NAME_add_entry_by_NID(n.get(), NID_commonName, type, reinterpret_cast<const unsigned char*>(cn.data()),
                                 static_cast<int>(cn.size()), at, 0) != 1)
    return nullptr;
  return n;
}

// Fast DDS's own log (stdout) with its security errors said once: it repeats them for each
// re-announcement of a refused participant's endpoints. Its access-control refusal names only our
// own endpoint ("Security manager returns an error for writer GUID", the local one): that is told
// once per local endpoint; any other security error once per text.
class SecurityLogOnce : public eprosima::fastdds::dds::StdoutConsumer {
 public:
  void Consume(const eprosima::fastdds::dds::Log::Entry& e) override {
    const std::string category = e.context.category ? e.context.category : "";
    static constexpr const char* kRefused = "Security manager returns an error for ";
    const auto at = e.message.find(kRefused);
    if (category.find("SECURITY") == std::string::npos && at == std::string::npos) return StdoutConsumer::Consume(e);
    std::lock_guard lock(mutex_);
    if (!said_.insert(e.message).second) return;
    if (at != std::string::npos)
      std::fprintf(stderr, "%s: security: access control refused a remote endpoint for our %s\n",
                   program_invocation_short_name, e.message.substr(at + std::strlen(kRefused)).c_str());
    else
      StdoutConsumer::Consume(e);
  }

 private:
  std::mutex mutex_;
  std::set<std::string> said_;
};

constexpr int kMaxRobotId = 64;  // the schema's largest scout id (mission.scouts)

struct State {
  std::optional<SecurityFiles> files;
  std::map<int, std::array<unsigned char, 6>> robot_prefix;  // robot id -> its certificate's prefix
};

State& state() {
  static State s;
  return s;
}

}  // namespace

SecurityFiles securityFiles(const fs::path& dir, const std::string& identity) {
  return {dir / "identity_ca.pem",     dir / "permissions_ca.pem", dir / "governance.p7s",
          dir / identity / "cert.pem", dir / identity / "key.pem", dir / identity / "permissions.p7s"};
}

std::string robotIdentity(int robot_id) { return robot_id == 0 ? "convoy" : "scout-" + std::to_string(robot_id); }

void checkSecurityFiles(const SecurityFiles& f) {
  auto cert = loadCert(f.certificate);
  verifyCert(cert.get(), f.certificate, f.identity_ca);
  checkKey(cert.get(), f);
  verifySigned(f.governance, f.permissions_ca);
  verifySigned(f.permissions, f.permissions_ca);
}

void addSecurityProperties(const SecurityFiles& f, eprosima::fastrtps::rtps::PropertyPolicy& properties) {
  const auto uri = [](const fs::path& p) { return "file://" + fs::absolute(p).lexically_normal().string(); };
  auto& p = properties.properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(f.identity_ca));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(f.certificate));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(f.private_key));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(f.permissions_ca));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(f.governance));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(f.permissions));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

void enableSecurity(const std::optional<std::string>& cli, const std::string& identity) {
  std::string dir = cli.value_or("");
  if (dir.empty())
    if (const char* env = std::getenv("ESCORT_SECURITY")) dir = env;
  if (dir.empty()) return;
  if (!fs::is_directory(dir))
    throw SecurityError("security: " + dir + ": not a directory (escort-pki init " + dir + ")");
  useSecurityFiles(securityFiles(dir, identity));
}

void useSecurityFiles(SecurityFiles files) {
  checkSecurityFiles(files);
  auto cert = loadCert(files.certificate);
  State s;
  for (int id = 0; id <= kMaxRobotId; ++id)
    if (auto name = subjectOf(X509_get_subject_name(cert.get()), robotIdentity(id)))
      s.robot_prefix[id] = prefixOf(name.get());
  s.files = std::move(files);
  state() = std::move(s);
  static std::once_flag once;
  std::call_once(once, [] {
    eprosima::fastdds::dds::Log::ClearConsumers();
    eprosima::fastdds::dds::Log::RegisterConsumer(std::make_unique<SecurityLogOnce>());
  });
}

const std::optional<SecurityFiles>& securityInUse() { return state().files; }

bool mayBeRobot(int robot_id, const eprosima::fastrtps::rtps::GuidPrefix_t& writer) {
  const auto& s = state();
  if (!s.files) return true;
  const auto it = s.robot_prefix.find(robot_id);
  return it != s.robot_prefix.end() && std::memcmp(it->second.data(), writer.value, it->second.size()) == 0;
}

}  // namespace escort::wire
