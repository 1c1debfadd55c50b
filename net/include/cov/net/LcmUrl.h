#pragma once

#include <string>

namespace cov::net {

/// LCM's own default provider (what lcm_create(NULL) uses without LCM_DEFAULT_URL).
inline constexpr const char* kLcmDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";
/// The kernel receive buffer asked for on udpm: LCM's default overflows under bursts
/// (docs/PLATFORM.md "LCM": 1-12 % lost without any fault).
inline constexpr int kRecvBufSize = 4194304;
/// Messages a subscription holds before LCM drops the next (LCM's default is 30).
inline constexpr int kDefaultQueueCapacity = 10000;

/// The URL a process opens: `flag` when not empty, else $LCM_DEFAULT_URL, else LCM's default;
/// a udpm URL without recv_buf_size gets `recv_buf_size=kRecvBufSize` appended.
std::string resolveLcmUrl(const std::string& flag);

/// The same policy for a URL already chosen.
std::string withReceiveBuffer(const std::string& url);

}  // namespace cov::net
