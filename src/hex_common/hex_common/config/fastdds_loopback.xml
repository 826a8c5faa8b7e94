<?xml version="1.0" encoding="UTF-8" ?>
<!-- hex_common's local-only DDS (Fast DDS 2.x, the RMW of ROS 2 Jazzy).

Loaded by hex_common.network.local_only() unless the user opts in to the network
(ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET, ROS_STATIC_PEERS, ROS_DISCOVERY_SERVER or their own
profile file). Every socket binds to 127.0.0.1: discovery is unicast to the loopback peers
(no multicast), data goes over shared memory, with UDP on loopback as the fallback.
Other ROS 2 processes on this machine (ros2 topic, RViz, Foxglove) still discover these nodes,
whatever their own discovery range. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>hex_loopback_udp</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList>
        <address>127.0.0.1</address>
      </interfaceWhiteList>
      <!-- participants per domain on this machine that initial-peer discovery reaches
           (rmw_fastrtps's LOCALHOST mode uses the same 32) -->
      <maxInitialPeersRange>32</maxInitialPeersRange>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>hex_shm</transport_id>
      <type>SHM</type>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="hex_local_only" is_default_profile="true">
    <rtps>
      <builtin>
        <metatrafficUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </metatrafficUnicastLocatorList>
        <initialPeersList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </initialPeersList>
      </builtin>
      <userTransports>
        <transport_id>hex_shm</transport_id>
        <transport_id>hex_loopback_udp</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
