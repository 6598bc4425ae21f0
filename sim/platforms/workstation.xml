<?xml version='1.0'?>
<!DOCTYPE platform SYSTEM "https://simgrid.org/simgrid.dtd">
<!-- This machine, for the validation against real runs: ranks on one node exchange messages
     through shared memory (Open MPI's vader: a few microseconds, several GB/s). Each rank
     gets a host of its own whose speed equals smpi/host-speed (1Gf), so a block computes in
     the simulation as long as it did when measured. -->
<platform version="4.1">
  <cluster id="workstation" prefix="node-" suffix="" radical="0-3" speed="1Gf" core="1"
           bw="5GBps" lat="2us" bb_bw="20GBps" bb_lat="0us"/>
</platform>
