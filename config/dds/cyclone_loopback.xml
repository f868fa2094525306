<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Eclipse Cyclone DDS 0.10 configuration, loopback only: the counterpart of aar_loopback.xml for a
  Cyclone host or image generator on the node's machine (the interoperability tests use it).
  UDPv4 on 127.0.0.1 only, no multicast, unicast discovery of the peers on 127.0.0.1 (participant
  indices 0 to 9 of the domain, the same RTPS port mapping as Fast DDS). Shared memory of Fast DDS
  is Fast DDS's own: a Cyclone participant talks to aar_node over UDP.
  Use it with CYCLONEDDS_URI=file://<path>, or pass its text to dds_create_domain().
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- HoseModel is about 63 kB: sent in UDP datagrams of up to 64 kB, fragmented below that -->
      <MaxMessageSize>65000B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
