#!/bin/bash
# Hosts emulated on one machine: network namespaces joined by veth pairs to a bridge.
#   netns_hosts.sh up PREFIX HOST...   PREFIX-op holds the bridge (10.231.0.1/24) and is where the
#                                      operator's tools run (phri run); each PREFIX-HOST gets eth0
#                                      (10.231.0.2, .3, ...) whose other end, HOST0, is on the bridge
#   netns_hosts.sh down PREFIX         removes every PREFIX-* namespace (their links go with them)
#   netns_hosts.sh cut|join PREFIX HOST   takes HOST's link down or up (at the bridge)
# Needs CAP_NET_ADMIN (root). Multicast (DDS discovery) is routed on each host's eth0. Each host's
# link takes phri's host network settings (deploy/sysctl; a namespace has no neigh/default keys of
# its own, so they are set per interface).
set -euo pipefail
cmd=${1:?up, down, cut or join}
prefix=${2:?a prefix for the namespace names}
shift 2
op="$prefix-op"

case "$cmd" in
  up)
    sysctls="$(cd "$(dirname "$0")/../.." && pwd)/deploy/sysctl/60-phri-network.conf"
    retrans_ms=$(sed -n 's/^net\.ipv4\.neigh\.default\.retrans_time_ms *= *\([0-9]*\)$/\1/p' "$sysctls")
    [ -n "$retrans_ms" ] || { echo "netns_hosts.sh: no net.ipv4.neigh.default.retrans_time_ms in $sysctls" >&2; exit 2; }
    ip netns add "$op"
    ip -n "$op" link set lo up
    ip -n "$op" link add br0 type bridge
    ip -n "$op" addr add 10.231.0.1/24 dev br0
    ip -n "$op" link set br0 up
    ip netns exec "$op" sysctl -qw "net.ipv4.neigh.br0.retrans_time_ms=$retrans_ms"
    ip -n "$op" route add 224.0.0.0/4 dev br0
    n=2
    for host in "$@"; do
      ns="$prefix-$host"
      ip netns add "$ns"
      ip -n "$ns" link set lo up
      ip -n "$op" link add "${host}0" type veth peer name eth0 netns "$ns"
      ip -n "$op" link set "${host}0" master br0
      ip -n "$op" link set "${host}0" up
      ip -n "$ns" addr add "10.231.0.$n/24" dev eth0
      ip -n "$ns" link set eth0 up
      ip netns exec "$ns" sysctl -qw "net.ipv4.neigh.eth0.retrans_time_ms=$retrans_ms"
      ip -n "$ns" route add 224.0.0.0/4 dev eth0
      n=$((n + 1))
    done
    ;;
  down)
    for ns in $(ip netns list | awk '{print $1}' | grep "^$prefix-" || true); do ip netns delete "$ns"; done
    ;;
  cut) ip -n "$op" link set "${1:?host}0" down ;;
  join) ip -n "$op" link set "${1:?host}0" up ;;
  *) echo "netns_hosts.sh: unknown command '$cmd' (up, down, cut, join)" >&2; exit 2 ;;
esac
