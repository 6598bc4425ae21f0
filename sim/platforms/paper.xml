<?xml version='1.0'?>
<!DOCTYPE platform SYSTEM "https://simgrid.org/simgrid.dtd">
<!-- The paper's cluster: 129 Pentium IV 3 GHz nodes with 1 GB RAM (node-0 runs the master,
     node-1..node-128 one slave each) on one switched 1 Gb Ethernet LAN, 50 us latency per
     link (about 100 us node to node through the switch, typical of Gigabit Ethernet with TCP).
     speed: a Pentium IV 3 GHz core computes this solver 4 times slower than one core of the
     calibration machine (sim/README.md), so 0.25Gf against smpi/host-speed 1Gf.
     The shared disk is not modelled: the office scene is built into the program and the
     results are written by the master after the solve. bb_bw: the switch backplane is not
     the bottleneck (a 32 Gb/s fabric); each node's 1 Gb/s link is. -->
<platform version="4.1">
  <cluster id="paper" prefix="node-" suffix="" radical="0-128" speed="0.25Gf" core="1"
           bw="125MBps" lat="50us" bb_bw="4GBps" bb_lat="0us"/>
</platform>
