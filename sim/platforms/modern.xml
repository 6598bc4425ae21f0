<?xml version='1.0'?>
<!DOCTYPE platform SYSTEM "https://simgrid.org/simgrid.dtd">
<!-- A modern cluster: 129 many-core nodes (node-0 runs the master, node-1..node-128 one slave
     each) on a 100 Gb/s network with 1 us latency and a full-bisection backbone.
     speed: one core of such a node is counted as fast as one core of the calibration machine
     (sim/README.md: smpi/host-speed is set to the same 1 Gf, so a block computes as long as
     it did on this machine). Run with network/model:CM02 so lat and bw mean what they say. -->
<platform version="4.1">
  <cluster id="modern" prefix="node-" suffix="" radical="0-128" speed="1Gf" core="64"
           bw="12.5GBps" lat="1us" bb_bw="1600GBps" bb_lat="0us"/>
</platform>
