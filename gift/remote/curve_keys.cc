#include "gift/remote/curve_keys.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <zmq.h>

#include "gift/core/error.h"

namespace gift::remote {
namespace fs = std::filesystem;

namespace {

constexpr const char* kHint = "make keys with `gift sim keys --out DIR` (docs/remote-protocol.md)";

bool is_z85_key(const std::string& s) {
  if (s.size() != 40) return false;
  uint8_t raw[32];
  return zmq_z85_decode(raw, s.c_str()) != nullptr;
}

}  // namespace

CurveKeyPair generate_key_pair() {
  if (!zmq_has("curve")) throw std::runtime_error("this libzmq has no CURVE security (built without libsodium)");
  char pub[41], sec[41];
  if (zmq_curve_keypair(pub, sec) != 0) throw std::runtime_error(std::string("zmq_curve_keypair: ") + zmq_strerror(zmq_errno()));
  return {pub, sec};
}

void write_key_pair(const std::string& dir, const std::string& name, const CurveKeyPair& pair) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string key = (fs::path(dir) / (name + ".key")).string();
  const std::string pub = (fs::path(dir) / (name + ".pub")).string();
  {
    // Secret first, created with 0600 before anything is written into it.
    std::ofstream f(key, std::ios::trunc);
    if (!f) throw InputError("key file '" + key + "'", "cannot be written");
    ::chmod(key.c_str(), 0600);
    f << "# gift CURVE key pair '" << name << "': keep secret\npublic " << pair.public_z85 << "\nsecret "
      << pair.secret_z85 << "\n";
  }
  std::ofstream f(pub, std::ios::trunc);
  if (!f) throw InputError("key file '" + pub + "'", "cannot be written");
  f << "# gift CURVE public key '" << name << "'\npublic " << pair.public_z85 << "\n";
}

CurveKeyPair read_key_file(const std::string& path, bool need_secret) {
  std::ifstream in(path);
  if (!in) throw InputError("key file '" + path + "'", "not found or not readable", kHint);
  CurveKeyPair pair;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    // Z85 uses '#': only a line starting with '#' is a comment.
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream s(line);
    std::string word, value, extra;
    if (!(s >> word)) continue;
    if (!(s >> value) || (s >> extra) || (word != "public" && word != "secret")) {
      throw InputError("key file '" + path + "' line " + std::to_string(line_no),
                       "expected \"public Z85\" or \"secret Z85\"", kHint);
    }
    if (!is_z85_key(value)) {
      throw InputError("key file '" + path + "' line " + std::to_string(line_no),
                       "not a 40-character Z85 key", kHint);
    }
    (word == "public" ? pair.public_z85 : pair.secret_z85) = value;
  }
  if (pair.public_z85.empty()) throw InputError("key file '" + path + "'", "has no public key", kHint);
  if (need_secret && pair.secret_z85.empty()) {
    throw InputError("key file '" + path + "'", "has no secret key (a .pub file given for a .key?)", kHint);
  }
  return pair;
}

std::vector<std::string> read_authorized_keys(const std::string& keys_dir) {
  const fs::path dir = fs::path(keys_dir) / "authorized_clients";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError("key directory '" + keys_dir + "'", "has no authorized_clients/ folder", kHint);
  }
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".pub") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  std::vector<std::string> keys;
  for (const std::string& f : files) keys.push_back(read_key_file(f, false).public_z85);
  if (keys.empty()) throw InputError("folder '" + dir.string() + "'", "holds no .pub key", kHint);
  return keys;
}

std::string default_keys_dir() {
  if (const char* d = std::getenv("GIFT_KEYS_DIR"); d && *d) return d;
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.config/gift/keys";
}

std::vector<std::string> make_key_directory(const std::string& dir, const std::string& client_name,
                                            bool overwrite) {
  std::vector<std::string> written;
  auto make = [&](const std::string& name) {
    const fs::path key = fs::path(dir) / (name + ".key");
    if (!overwrite && fs::exists(key)) return;
    write_key_pair(dir, name, generate_key_pair());
    written.push_back(key.string());
    written.push_back((fs::path(dir) / (name + ".pub")).string());
  };
  make("server");
  make(client_name);
  const fs::path auth = fs::path(dir) / "authorized_clients";
  fs::create_directories(auth);
  const fs::path pub = fs::path(dir) / (client_name + ".pub");
  const fs::path authorized = auth / (client_name + ".pub");
  if (overwrite || !fs::exists(authorized)) {
    fs::copy_file(pub, authorized, fs::copy_options::overwrite_existing);
    written.push_back(authorized.string());
  }
  return written;
}

}  // namespace gift::remote
