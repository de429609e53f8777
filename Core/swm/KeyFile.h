#ifndef swm_KeyFile_h
#define swm_KeyFile_h

#include <string>

namespace swm
{

/**
 * The key kept in a file: all its bytes, less one trailing newline (LF or CRLF), so that a key
 * written with `echo` works. Keeping the key in a file keeps it out of shell histories,
 * ParaView's Python traces and saved states, which record only the file's name.
 * Throws swm::Error when the file cannot be read or holds no key.
 */
std::string readKeyFile(const std::string& path);

/// Overwrites the string's characters with zeros, so that a key leaves no copy in freed memory.
void wipe(std::string& secret);

/// A key held for one computation; its characters are overwritten with zeros when it goes.
struct SecretKey
{
  SecretKey() = default;
  SecretKey(const SecretKey&) = delete;
  SecretKey& operator=(const SecretKey&) = delete;
  ~SecretKey() { wipe(this->value); }

  /// The key itself.
  std::string value;
};

} // namespace swm

#endif
