<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS 2.9 profiles for phri. Select with the flags "profiles FILE" and "profile NAME" of each process, or set
     FASTRTPS_DEFAULT_PROFILES_FILE. See docs/deployment.md. -->
<dds>
  <profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
    <transport_descriptors>
      <!-- Loopback only: nothing leaves 127.0.0.1. Used by tests and single-host simulation. -->
      <transport_descriptor>
        <transport_id>phri_udp_loopback</transport_id>
        <type>UDPv4</type>
        <!-- Discovery probes this many participant ids per host: room for a whole system. -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <non_blocking_send>true</non_blocking_send>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
      <!-- UDPv4 on every interface, multicast discovery: the robot's network between hosts.
           Sends never block: a peer whose link is down holds the socket's send buffer with datagrams
           queued for its address resolution, and a blocking send then stalled the whole control loop
           (phri-base-control blocked 0.6-1.6 s by a 1 s cut, in sock_alloc_send_pskb). Dropped
           instead: best-effort streams are newest-only, reliable ones are repaired. -->
      <transport_descriptor>
        <transport_id>phri_udp</transport_id>
        <type>UDPv4</type>
        <non_blocking_send>true</non_blocking_send>
      </transport_descriptor>
      <!-- Shared memory between the processes of one host (segments of 2 MB per participant). -->
      <transport_descriptor>
        <transport_id>phri_shm</transport_id>
        <type>SHM</type>
        <segment_size>2097152</segment_size>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Default: Fast DDS builtin transports (shared memory + UDPv4 multicast discovery), for
         arm and base processes on separate computers on the robot's network. -->
    <participant profile_name="phri" is_default_profile="true">
      <rtps>
        <name>phri</name>
        <builtin>
          <discovery_config>
            <!-- Every 0.5 s, not Fast DDS's 3 s: a participant that joins a running system (phri estop,
                 topic watch, monitor) is found by the others at once, but hears of them only at their
                 next announcement (measured with Fast DDS 2.9: 2.8-3.0 s with 3 s, 0.39-0.51 s with 0.5 s). -->
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Hosts on a network, every sample on the wire: UDPv4 only (multicast discovery, unicast
         data), no shared memory. For hosts emulated as network namespaces on one machine, where
         shared memory would carry the data past a cut link; on separate computers "phri" is the same. -->
    <participant profile_name="phri_hosts">
      <rtps>
        <name>phri_hosts</name>
        <builtin>
          <discovery_config>
            <!-- 0.5 s: see the profile "phri" -->
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>phri_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- Loopback-only: unicast discovery on 127.0.0.1, no multicast, no shared memory. -->
    <participant profile_name="phri_loopback">
      <rtps>
        <name>phri_loopback</name>
        <userTransports>
          <transport_id>phri_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <!-- 0.5 s: see the profile "phri" -->
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator>
            <udpv4>
              <address>127.0.0.1</address>
            </udpv4>
          </locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>

    <!-- One host, data over shared memory: discovery as phri_loopback (unicast on 127.0.0.1), user
         data through shared-memory segments (no socket send per reader). -->
    <participant profile_name="phri_local_shm">
      <rtps>
        <name>phri_local_shm</name>
        <userTransports>
          <transport_id>phri_shm</transport_id>
          <transport_id>phri_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <!-- 0.5 s: see the profile "phri" -->
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
