#!/usr/bin/env bash
# The live network of the measured suite (README.md): two hosts joined through a Linux bridge,
# each in its own network namespace, veth links shaped to 100 Mbit/s; a time-triggered
# sender and two best-effort flooders; captures on the receiver (and the sender) interface.
#
#   host A (netns <p>a)           bridge (netns <p>br)              host B (netns <p>b)
#   a0 ==veth== a1 --[br0]-- b1 ==veth== b0
#   ttesim-tt-sender (TT)           ttesim-be-flooder (BE, flow 2)    ttesim-capture -> rx.pcap
#   ttesim-be-flooder (BE, flow 1)                                   [dumpcap -> rx_dumpcap.pcapng]
#   ttesim-capture -> tx.pcap
#
# Shaping, on a0 (A -> bridge) and b1 (bridge -> B), the two transmitting ports:
#   root tbf 100 Mbit/s, overhead 24 B, burst one frame — the wire: a frame leaves when its
#     own transmission time has passed (FCS 4 + preamble/SFD 8 + IFG 12 B counted);
#   its child htb: class 10:10 prio 0 for TT frames (u32 on the destination MAC: the CT marker
#     0x03040506 in bytes 0..3), class 10:20 prio 1 for everything else (BE, a short FIFO).
# htb alone would charge a frame after it leaves, so a frame would never wait for its own
# transmission time and the delay would not grow with the size (README.md, "Why tbf").
#
# Usage: live.sh --bin DIR --out DIR [--sizes 64,124,...] [--count N] [--period 1ms]
#                [--offset 100us] [--dumpcap]
# Exit codes: 0 done; 3 this machine cannot run it (not root, no ip netns, no tbf/htb: the
# reason is the last line on stderr); 1 anything else failed. The namespaces are always
# removed, also on errors and signals (trap).
set -u
bin= out= sizes=64 count=1000 period=1ms offset=100us dumpcap=0
while [ $# -gt 0 ]; do
    case "$1" in
        --bin) bin=$2; shift 2 ;;
        --out) out=$2; shift 2 ;;
        --sizes) sizes=$2; shift 2 ;;
        --count) count=$2; shift 2 ;;
        --period) period=$2; shift 2 ;;
        --offset) offset=$2; shift 2 ;;
        --dumpcap) dumpcap=1; shift ;;
        *) echo "live.sh: unknown argument $1" >&2; exit 1 ;;
    esac
done
[ -n "$bin" ] && [ -n "$out" ] || { echo "live.sh: --bin and --out are required" >&2; exit 1; }

skip() { echo "skipped: $*" >&2; exit 3; }
[ "$(id -u)" = 0 ] || skip "not root (network namespaces and tc need root)"
command -v ip >/dev/null || skip "no 'ip' command (iproute2)"
command -v tc >/dev/null || skip "no 'tc' command (iproute2)"
ip netns list >/dev/null 2>&1 || skip "'ip netns' does not work here"
for t in ttesim-tt-sender ttesim-be-flooder ttesim-capture; do
    [ -x "$bin/$t" ] || { echo "live.sh: $bin/$t not built (cmake --build build --target $t)" >&2; exit 1; }
done
if [ "$dumpcap" = 1 ] && ! command -v dumpcap >/dev/null; then
    echo "live.sh: --dumpcap given but dumpcap is not installed" >&2; exit 1
fi

mkdir -p "$out" || exit 1
p="ttesim-m$$-"          # unique per run: concurrent runs do not meet
A=${p}a B=${p}b BR=${p}br
pids=()
cleanup() {
    for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
    wait 2>/dev/null
    for n in "$A" "$B" "$BR"; do ip netns del "$n" 2>/dev/null; done
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

# Foreground only: a background job must be `ip netns exec ... &` itself, so that $! is the
# tool's pid (ip execs it) and not a subshell's.
in_ns() { local ns=$1; shift; ip netns exec "$ns" "$@"; }
die() { echo "live.sh: $*" >&2; exit 1; }

for n in "$A" "$B" "$BR"; do ip netns add "$n" || skip "cannot create a network namespace"; done
ip link add a0 netns "$A" type veth peer name a1 netns "$BR" || skip "cannot create veth pairs"
ip link add b0 netns "$B" type veth peer name b1 netns "$BR" || die "cannot create veth pairs"
ip -n "$A" link set a0 address 0a:00:00:00:00:01
ip -n "$B" link set b0 address 0a:00:00:00:00:03
for n in "$A" "$B" "$BR"; do   # no IPv6 chatter (router solicitations, MLD) on the links
    in_ns "$n" sysctl -qw net.ipv6.conf.all.disable_ipv6=1 net.ipv6.conf.default.disable_ipv6=1 2>/dev/null
done
ip -n "$BR" link add br0 type bridge || skip "no Linux bridge support"
ip -n "$BR" link set a1 master br0 && ip -n "$BR" link set b1 master br0 || die "cannot enslave the veths"
for l in a1 b1 br0; do ip -n "$BR" link set "$l" up; done
ip -n "$A" link set a0 up && ip -n "$B" link set b0 up || die "cannot bring the links up"

shape() {   # netns device be-queue-frames
    local ns=$1 d=$2 q=$3
    in_ns "$ns" tc qdisc add dev "$d" root handle 1: tbf rate 100mbit burst 1540 latency 200ms overhead 24 \
        || skip "no tbf qdisc"
    in_ns "$ns" tc qdisc add dev "$d" parent 1:1 handle 10: htb default 20 2>/dev/null || skip "no htb qdisc"
    in_ns "$ns" tc class add dev "$d" parent 10: classid 10:1 htb rate 1gbit ceil 1gbit 2>/dev/null &&
        in_ns "$ns" tc class add dev "$d" parent 10:1 classid 10:10 htb rate 500mbit ceil 1gbit prio 0 2>/dev/null &&
        in_ns "$ns" tc class add dev "$d" parent 10:1 classid 10:20 htb rate 500mbit ceil 1gbit prio 1 2>/dev/null &&
        in_ns "$ns" tc qdisc add dev "$d" parent 10:20 handle 20: pfifo limit "$q" || die "htb classes on $d"
    in_ns "$ns" tc filter add dev "$d" parent 10: protocol all prio 1 u32 \
        match u16 0x0304 0xffff at -14 match u16 0x0506 0xffff at -12 flowid 10:10 || skip "no u32 filter"
}
shape "$A" a0 64     # A's flooder keeps this queue full (it blocks on its socket buffer)
shape "$BR" b1 64    # the bridge's port towards B, overloaded by both floods

# Captures: only the TT frames (BPF on the CT marker), so the floods cost them nothing.
filter='ether[0:4] = 0x03040506'
ip netns exec "$B" "$bin/ttesim-capture" --iface b0 --out "$out/rx.pcap" --filter "$filter" --ready "$out/.rx_ready" \
    --duration 300s 2>"$out/capture_rx.log" &
pids+=($!)
ip netns exec "$A" "$bin/ttesim-capture" --iface a0 --out "$out/tx.pcap" --filter "$filter" --ready "$out/.tx_ready" \
    --duration 300s 2>"$out/capture_tx.log" &
pids+=($!)
if [ "$dumpcap" = 1 ]; then
    ip netns exec "$B" dumpcap -q -i b0 -f "$filter" -w "$out/rx_dumpcap.pcapng" 2>"$out/dumpcap.log" &
    pids+=($!)
fi
for i in $(seq 1 100); do
    [ -f "$out/.rx_ready" ] && [ -f "$out/.tx_ready" ] && break
    sleep 0.05
done
[ -f "$out/.rx_ready" ] && [ -f "$out/.tx_ready" ] || die "captures did not start (see $out/capture_*.log)"
if [ "$dumpcap" = 1 ]; then   # dumpcap says nothing when it is live: give it a moment
    sleep 1
fi

# The floods run for the whole TT sequence plus a margin at both ends.
n_sizes=$(echo "$sizes" | tr ',' '\n' | wc -l)
period_us=$(echo "$period" | sed -n 's/^\([0-9]*\)ms$/\1000/p; s/^\([0-9]*\)us$/\1/p')
[ -n "$period_us" ] || die "--period must be a whole number of ms or us, got $period"
flood_s=$(( count * period_us / 1000000 + 2 ))
ip netns exec "$A" "$bin/ttesim-be-flooder" --iface a0 --dst 0a:00:00:00:00:03 --flow 1 --queue 48 --priority 20 \
    --duration "${flood_s} s" >"$out/flood_a.log" 2>&1 &
pids+=($!)
ip netns exec "$BR" "$bin/ttesim-be-flooder" --iface b1 --dst 0a:00:00:00:00:03 --flow 2 --queue 48 --priority 20 \
    --duration "${flood_s} s" >"$out/flood_br.log" 2>&1 &
pids+=($!)
sleep 0.5   # the queues fill
in_ns "$A" "$bin/ttesim-tt-sender" --iface a0 --sizes "$sizes" --count "$count" \
    --period "${period/ms/ ms}" --offset "${offset/us/ us}" --start-delay "100 ms" >"$out/sender.log" 2>&1 \
    || die "the TT sender failed: $(cat "$out/sender.log")"

sleep 0.3   # the last frames reach the captures
{
    echo "kernel: $(uname -r)"
    echo "sizes: $sizes ($n_sizes), frames: $count, period: $period, offset: $offset"
    cat "$out/sender.log" "$out/flood_a.log" "$out/flood_br.log"
    echo "--- a0 (host A -> bridge)"; in_ns "$A" tc -s qdisc show dev a0
    echo "--- b1 (bridge -> host B)"; in_ns "$BR" tc -s qdisc show dev b1
} >"$out/setup.txt" 2>&1
for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
rc=0
for pid in "${pids[@]}"; do wait "$pid" || true; done
pids=()
cat "$out/capture_rx.log" "$out/capture_tx.log" >>"$out/setup.txt"
grep -q " 0 dropped" "$out/capture_rx.log" || { echo "live.sh: the receiver capture lost frames" >&2; rc=1; }
rm -f "$out/.rx_ready" "$out/.tx_ready"
exit $rc
