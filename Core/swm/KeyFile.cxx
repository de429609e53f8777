#include "swm/KeyFile.h"

#include "swm/Types.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace swm
{

std::string readKeyFile(const std::string& path)
{
  std::error_code status;
  if (std::filesystem::is_directory(path, status))
  {
    throw Error("the key file " + path + " is a folder");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file)
  {
    throw Error("cannot read the key file " + path);
  }
  std::string key((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad())
  {
    wipe(key);
    throw Error("cannot read the key file " + path);
  }
  if (!key.empty() && key.back() == '\n')
  {
    key.pop_back();
    if (!key.empty() && key.back() == '\r')
    {
      key.pop_back();
    }
  }
  if (key.empty())
  {
    throw Error("the key file " + path + " is empty");
  }
  return key;
}

void wipe(std::string& secret)
{
  std::fill(secret.begin(), secret.end(), '\0');
}

} // namespace swm
