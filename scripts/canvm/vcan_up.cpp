// nbvscout-vcan-up: creates a vcan link and sets it up, through rtnetlink.
//
// The CAN VM's init needs a vcan0, and busybox's ip cannot create links of
// kind "vcan". This sends one RTM_NEWLINK request (NLM_F_CREATE | NLM_F_EXCL)
// with IFLA_IFNAME, IFLA_LINKINFO { IFLA_INFO_KIND = "vcan" } and IFF_UP, and
// waits for the kernel's acknowledgement. Usage: nbvscout-vcan-up NAME.
// It exits 0 when the link exists and is up, 1 with a message otherwise.
//
// Memory: one 512-byte request and one 4 KiB reply buffer on the stack.
#include <linux/if.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace {

struct Request {
  nlmsghdr header;
  ifinfomsg info;
  char attributes[448];
};

rtattr* add_attribute(Request& request, unsigned short type, const void* data, std::size_t size) {
  auto* attribute = reinterpret_cast<rtattr*>(reinterpret_cast<char*>(&request) +
                                              NLMSG_ALIGN(request.header.nlmsg_len));
  attribute->rta_type = type;
  attribute->rta_len = static_cast<unsigned short>(RTA_LENGTH(size));
  if (size > 0) std::memcpy(RTA_DATA(attribute), data, size);
  request.header.nlmsg_len = NLMSG_ALIGN(request.header.nlmsg_len) + RTA_ALIGN(attribute->rta_len);
  return attribute;
}

void close_nest(Request& request, rtattr* nest) {
  nest->rta_len = static_cast<unsigned short>(reinterpret_cast<char*>(&request) +
                                              request.header.nlmsg_len -
                                              reinterpret_cast<char*>(nest));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::strlen(argv[1]) >= IFNAMSIZ) {
    std::fprintf(stderr, "usage: nbvscout-vcan-up NAME (at most %d characters)\n", IFNAMSIZ - 1);
    return 1;
  }
  const int fd = socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
  if (fd < 0) {
    std::fprintf(stderr, "nbvscout-vcan-up: netlink socket: %s\n", std::strerror(errno));
    return 1;
  }
  Request request{};
  request.header.nlmsg_len = NLMSG_LENGTH(sizeof(ifinfomsg));
  request.header.nlmsg_type = RTM_NEWLINK;
  request.header.nlmsg_flags = NLM_F_REQUEST | NLM_F_CREATE | NLM_F_EXCL | NLM_F_ACK;
  request.header.nlmsg_seq = 1;
  request.info.ifi_family = AF_UNSPEC;
  request.info.ifi_flags = IFF_UP;
  request.info.ifi_change = IFF_UP;
  add_attribute(request, IFLA_IFNAME, argv[1], std::strlen(argv[1]) + 1);
  rtattr* link_info = add_attribute(request, IFLA_LINKINFO, nullptr, 0);
  add_attribute(request, IFLA_INFO_KIND, "vcan", 4);
  close_nest(request, link_info);

  sockaddr_nl kernel{};
  kernel.nl_family = AF_NETLINK;
  if (sendto(fd, &request, request.header.nlmsg_len, 0, reinterpret_cast<sockaddr*>(&kernel),
             sizeof(kernel)) < 0) {
    std::fprintf(stderr, "nbvscout-vcan-up: send: %s\n", std::strerror(errno));
    close(fd);
    return 1;
  }
  char reply[4096];
  const ssize_t n = recv(fd, reply, sizeof(reply), 0);
  close(fd);
  if (n < static_cast<ssize_t>(NLMSG_LENGTH(sizeof(nlmsgerr)))) {
    std::fprintf(stderr, "nbvscout-vcan-up: short or no reply from the kernel\n");
    return 1;
  }
  const auto* header = reinterpret_cast<const nlmsghdr*>(reply);
  if (header->nlmsg_type != NLMSG_ERROR) {
    std::fprintf(stderr, "nbvscout-vcan-up: unexpected reply type %u\n", header->nlmsg_type);
    return 1;
  }
  const auto* error = static_cast<const nlmsgerr*>(NLMSG_DATA(header));
  if (error->error != 0) {
    std::fprintf(stderr, "nbvscout-vcan-up: creating %s: %s\n", argv[1], std::strerror(-error->error));
    return 1;
  }
  return 0;
}
