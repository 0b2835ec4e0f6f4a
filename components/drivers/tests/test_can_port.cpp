#include "phri/drivers/can_port.hpp"

#include <gtest/gtest.h>

#include <linux/can/error.h>
#include <sys/socket.h>
#include <unistd.h>

using namespace phri::drivers;

TEST(SocketPairCanPort, CarriesFramesBothWaysWithTheirBytes) {
  auto bus = makeSocketPairBus();
  CanFrame f;
  f.id = 0x0E4;
  f.dlc = 3;
  f.data = {1, 2, 3};
  ASSERT_EQ(bus.a.send(f), CanResult::Ok);
  CanFrame g;
  CanErrorFrame e;
  ASSERT_EQ(bus.b.receive(g, e, 100000), CanResult::Ok);
  EXPECT_EQ(g.id, 0x0E4u);
  EXPECT_EQ(g.dlc, 3);
  EXPECT_EQ(g.data[2], 3);
  EXPECT_GT(g.stamp_ns, 0);
  EXPECT_EQ(bus.b.receive(g, e, 1000), CanResult::Timeout);
  CanFrame x;
  x.id = 0x1ABCDEF0;
  x.extended = true;
  x.dlc = 8;
  ASSERT_EQ(bus.b.send(x), CanResult::Ok);
  ASSERT_EQ(bus.a.receive(g, e, 100000), CanResult::Ok);
  EXPECT_TRUE(g.extended);
  EXPECT_EQ(g.id, 0x1ABCDEF0u);
}

TEST(SocketPairCanPort, FiltersAsSocketCanDoesAndLetsErrorFramesThrough) {
  auto bus = makeSocketPairBus();
  bus.b.setFilters({{0x0A0, 0x7E0}});  // 0x0A0..0x0BF: the PowerCube replies
  CanFrame other;
  other.id = 0x0E1;
  other.dlc = 1;
  CanFrame reply;
  reply.id = 0x0A1;
  reply.dlc = 2;
  ASSERT_EQ(bus.a.send(other), CanResult::Ok);
  ASSERT_EQ(bus.a.send(reply), CanResult::Ok);
  CanFrame g;
  CanErrorFrame e;
  ASSERT_EQ(bus.b.receive(g, e, 100000), CanResult::Ok);
  EXPECT_EQ(g.id, 0x0A1u);
  CanErrorFrame off;
  off.bus_off = true;
  ASSERT_EQ(bus.a.sendErrorFrame(off), CanResult::Ok);
  ASSERT_EQ(bus.b.receive(g, e, 100000), CanResult::ErrorFrame);
  EXPECT_TRUE(e.bus_off);
  EXPECT_EQ(describe(e), "bus off");
}

TEST(SocketPairCanPort, ReportsAClosedPeerAndAnOversizedFrame) {
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
  SocketPairCanPort a(fds[0], "a");
  CanFrame f;
  f.dlc = 9;
  EXPECT_EQ(a.send(f), CanResult::Invalid);
  { SocketPairCanPort b(fds[1], "b"); }  // the peer (an emulator process) is gone
  CanFrame g;
  CanErrorFrame e;
  EXPECT_EQ(a.receive(g, e, 100000), CanResult::Closed);
  f.dlc = 1;
  EXPECT_EQ(a.send(f), CanResult::Closed);
}

TEST(CanErrorFrames, DecodeTheControllerStatesOfLinuxCanError) {
  struct can_frame raw {};
  raw.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL | CAN_ERR_ACK;
  raw.can_dlc = CAN_ERR_DLC;
  raw.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  const CanErrorFrame e = decodeErrorFrame(raw);
  EXPECT_FALSE(e.bus_off);
  EXPECT_TRUE(e.error_passive);
  EXPECT_TRUE(e.no_ack);
  EXPECT_EQ(describe(e), "error passive, no acknowledge");
}

TEST(SocketCanPort, AMissingInterfaceIsAClearError) {
  try {
    SocketCanPort p("phrinocan0");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& ex) {
    const std::string m = ex.what();
    // Either the kernel has no CAN at all, or the interface is absent: both name it.
    EXPECT_TRUE(m.rfind("CAN interface 'phrinocan0': ", 0) == 0) << m;
  }
  EXPECT_THROW(SocketCanPort("this-name-is-far-too-long"), std::runtime_error);
}

TEST(UnixBus, ConnectsTwoProcessesEndsAndSaysWhoIsMissing) {
  UnixBusListener listener("phri-test-" + std::to_string(::getpid()));
  auto driver = connectUnixBus(listener.name(), 1.0);
  auto emulator = listener.accept(100000);
  ASSERT_TRUE(emulator);
  CanFrame f;
  f.id = 0x0C1;
  f.dlc = 2;
  f.data = {0x0A, 0x20};
  ASSERT_EQ(driver->send(f), CanResult::Ok);
  CanFrame g;
  CanErrorFrame e;
  ASSERT_EQ(emulator->receive(g, e, 100000), CanResult::Ok);
  EXPECT_EQ(g.id, 0x0C1u);
  EXPECT_EQ(driver->name(), "unix:" + listener.name());
  try {
    connectUnixBus("phri-nobody-" + std::to_string(::getpid()), 0.05);
    FAIL();
  } catch (const std::runtime_error& ex) {
    EXPECT_EQ(std::string(ex.what()).rfind("test CAN bus 'phri-nobody-", 0), 0u) << ex.what();
  }
  EXPECT_THROW(UnixBusListener(""), std::runtime_error);
}
