#include "glocal_ros/xmlrpc_backlog.h"

#include <dirent.h>
#include <netinet/in.h>
#include <ros/xmlrpc_manager.h>
#include <sys/socket.h>

#include <cstdlib>
#include <string>

namespace glocal_ros {

void widenXmlRpcBacklog() {
  const int port = ros::XMLRPCManager::instance()->getServerPort();
  if (port <= 0) return;
  // XMLRPCManager does not hand out its socket: find this process's listening TCP socket on that port.
  DIR* dir = opendir("/proc/self/fd");
  if (dir == nullptr) return;
  while (const dirent* entry = readdir(dir)) {
    char* end = nullptr;
    const long fd = std::strtol(entry->d_name, &end, 10);
    if (end == entry->d_name || *end != '\0' || fd == dirfd(dir)) continue;
    int listening = 0;
    socklen_t len = sizeof listening;
    if (getsockopt(static_cast<int>(fd), SOL_SOCKET, SO_ACCEPTCONN, &listening, &len) != 0 || !listening) continue;
    sockaddr_storage address{};
    len = sizeof address;
    if (getsockname(static_cast<int>(fd), reinterpret_cast<sockaddr*>(&address), &len) != 0) continue;
    int bound = -1;
    if (address.ss_family == AF_INET) bound = ntohs(reinterpret_cast<const sockaddr_in&>(address).sin_port);
    if (address.ss_family == AF_INET6) bound = ntohs(reinterpret_cast<const sockaddr_in6&>(address).sin6_port);
    if (bound == port) listen(static_cast<int>(fd), SOMAXCONN);  // a failure leaves roscpp's backlog
  }
  closedir(dir);
}

}  // namespace glocal_ros
