#pragma once
// roscpp's XML-RPC server (the one peers ask for a topic with requestTopic) listens with a
// backlog of 5, XmlRpcServer::bindAndListen's default. When the ten agents of a launch ask one
// node for its topics at once, the kernel drops the connections beyond that, and each caller's
// TCP tries again only after 1 s (SYN retransmission): one start-up in three here lost a second
// so (docs/design.md §13). listen() called again on the listening socket only raises its backlog.

namespace glocal_ros {

// Call once after the first NodeHandle (roscpp's XML-RPC server runs from then on). When the
// server's socket is not found, nothing changes: roscpp's default stays.
void widenXmlRpcBacklog();

}  // namespace glocal_ros
