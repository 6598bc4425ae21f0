<?xml version='1.0'?>
<!DOCTYPE platform SYSTEM "https://simgrid.org/simgrid.dtd">
<!-- 16 nodes on 1 Gb Ethernet, for the SMPI test of the runtime. -->
<platform version="4.1">
  <cluster id="lan" prefix="node-" suffix="" radical="0-15" speed="1Gf" bw="125MBps" lat="50us"/>
</platform>
