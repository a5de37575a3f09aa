// CURVE key pairs (ZeroMQ's CurveZMQ: Curve25519 through libsodium) and
// the key directory both ends read.
//
// Key directory (default $GIFT_KEYS_DIR, else ~/.config/gift/keys), made by
// `gift sim keys --out DIR`:
//   server.key                 server key pair   (mode 0600; stays on the robot side)
//   server.pub                 server public key (copied to every client)
//   client.key                 client key pair   (mode 0600; stays on the client side)
//   client.pub                 client public key
//   authorized_clients/*.pub   the client public keys the server accepts
// File format: text lines "public Z85" and (in .key files only) "secret Z85",
// Z85 being ZeroMQ's 40-character encoding of a 32-byte key; lines starting
// with '#' are comments (Z85 itself uses '#').
#pragma once

#include <string>
#include <vector>

namespace gift::remote {

struct CurveKeyPair {
  std::string public_z85;  // 40 characters
  std::string secret_z85;  // 40 characters; empty for a public key alone
};

// A fresh pair from zmq_curve_keypair. Throws std::runtime_error if this
// libzmq has no CURVE.
CurveKeyPair generate_key_pair();

// Writes `name`.key (mode 0600) and `name`.pub into dir (created). Throws
// gift::InputError naming the file if it cannot be written.
void write_key_pair(const std::string& dir, const std::string& name, const CurveKeyPair& pair);
// Reads a .key (needs the secret) or .pub file. Throws gift::InputError
// naming the file and a hint (`gift sim keys`) if missing or malformed.
CurveKeyPair read_key_file(const std::string& path, bool need_secret);
// The public keys of dir/authorized_clients/*.pub (sorted by file name).
// Throws gift::InputError if the folder is missing or holds no key.
std::vector<std::string> read_authorized_keys(const std::string& keys_dir);

// $GIFT_KEYS_DIR, else $HOME/.config/gift/keys.
std::string default_keys_dir();

// Makes a full directory: server and client pairs, the client authorized.
// Existing key files are kept unless overwrite; returns the files written.
std::vector<std::string> make_key_directory(const std::string& dir, const std::string& client_name = "client",
                                            bool overwrite = false);

}  // namespace gift::remote
