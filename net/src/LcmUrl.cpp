#include <cov/net/LcmUrl.h>

#include <cstdlib>

namespace cov::net {

std::string withReceiveBuffer(const std::string& url) {
  if (url.rfind("udpm://", 0) != 0 || url.find("recv_buf_size") != std::string::npos) return url;
  return url + (url.find('?') == std::string::npos ? "?" : "&") +
         "recv_buf_size=" + std::to_string(kRecvBufSize);
}

std::string resolveLcmUrl(const std::string& flag) {
  if (!flag.empty()) return withReceiveBuffer(flag);
  const char* env = std::getenv("LCM_DEFAULT_URL");
  if (env && *env) return withReceiveBuffer(env);
  return withReceiveBuffer(kLcmDefaultUrl);
}

}  // namespace cov::net
