// Independent check of reckon's MAVLink v2 codec against node-mavlink over
// real UDP datagrams on loopback, in both directions, with field values
// compared exactly (floats as float32).
//
//   node check.mjs RECKON_BINARY [RECKON_UAV_BINARY]
import dgram from 'node:dgram'
import fs from 'node:fs'
import { spawn } from 'node:child_process'
import {
  MavLinkProtocolV2, MavLinkPacketSplitter, MavLinkPacketParser, MavLinkPacketSignature, minimal, common,
} from 'node-mavlink'

const RECKON = process.argv[2]
const UAV = process.argv[3]
if (!RECKON) { console.error('usage: node check.mjs RECKON [RECKON_UAV]'); process.exit(2) }

let failures = 0
function check(cond, what) {
  if (cond) console.log('ok   ' + what)
  else { console.log('FAIL ' + what); failures++ }
}
setTimeout(() => { console.log('FAIL watchdog: the check took more than 90 s'); process.exit(1) }, 90000).unref()

const CLASSES = { HEARTBEAT: minimal.Heartbeat, ATTITUDE: common.Attitude, MANUAL_CONTROL: common.ManualControl,
  NAMED_VALUE_FLOAT: common.NamedValueFloat }
const BY_ID = Object.fromEntries(Object.values(CLASSES).map(c => [c.MSG_ID, c]))

// Field values in MAVLink (snake_case) names; every one is exact in its type.
const SAMPLES = {
  HEARTBEAT: { custom_mode: 65543, type: 1, autopilot: 3, base_mode: 81, system_status: 4, mavlink_version: 3 },
  ATTITUDE: { time_boot_ms: 987654, roll: 0.0123, pitch: -0.1234, yaw: 3.0, rollspeed: 0.001, pitchspeed: 0.25,
    yawspeed: -0.002 },
  MANUAL_CONTROL: { x: -732, y: 15, z: 500, r: -3, buttons: 257, target: 1, enabled_extensions: 1, s: 321 },
  NAMED_VALUE_FLOAT: { time_boot_ms: 1000, name: 'AOA', value: 0.0789 },
}

function expected(cls, values, field) {
  const v = values[field.source] ?? (field.type.startsWith('char') ? '' : 0)
  return field.type === 'float' ? Math.fround(v) : v
}

function build(name, values) {
  const cls = CLASSES[name]
  const msg = new cls()
  for (const f of cls.FIELDS) msg[f.name] = values[f.source] ?? (f.type.startsWith('char') ? '' : 0)
  return msg
}

function encode(name, values, seq, sysid = 1, compid = 1) {
  return new MavLinkProtocolV2(sysid, compid).serialize(build(name, values), seq)
}

function run(args, { capture = true } = {}) {
  return new Promise((resolve, reject) => {
    const p = spawn(RECKON, args, { stdio: ['ignore', capture ? 'pipe' : 'ignore', 'pipe'] })
    let out = '', err = ''
    if (capture) p.stdout.on('data', d => { out += d })
    p.stderr.on('data', d => { err += d })
    p.on('error', reject)
    p.on('close', code => resolve({ code, out, err }))
  })
}

function freePort() {
  return new Promise(resolve => {
    const s = dgram.createSocket('udp4')
    s.bind(0, '127.0.0.1', () => { const port = s.address().port; s.close(() => resolve(port)) })
  })
}

// True once some process has bound UDP `port` (read-only look at the kernel
// table, so it cannot race with the process being waited for).
function udpBound(port) {
  const hex = port.toString(16).toUpperCase().padStart(4, '0')
  return fs.readFileSync('/proc/net/udp', 'utf8').split('\n').some(l => l.trim().split(/\s+/)[1]?.endsWith(':' + hex))
}

async function waitBound(port, timeoutMs = 10000) {
  const end = Date.now() + timeoutMs
  while (!udpBound(port)) {
    if (Date.now() > end) throw new Error('nothing bound UDP port ' + port)
    await new Promise(r => setTimeout(r, 20))
  }
}

const sleep = ms => new Promise(r => setTimeout(r, ms))

// ---- node-mavlink encodes, reckon decodes --------------------------------
async function nodeToReckon() {
  console.log('# node-mavlink -> reckon link listen')
  const port = await freePort()
  const listen = run(['link', 'listen', '--port', String(port), '--count', '6', '--timeout', '20', '--json'])
  await waitBound(port)
  const tx = dgram.createSocket('udp4')
  const send = buf => new Promise((res, rej) => tx.send(buf, port, '127.0.0.1', e => (e ? rej(e) : res())))

  const corrupted = encode('ATTITUDE', SAMPLES.ATTITUDE, 3)
  corrupted[14] ^= 0x10
  const signedKey = MavLinkPacketSignature.key('reckon test key')
  const signedProto = new MavLinkProtocolV2(1, 1, MavLinkProtocolV2.IFLAG_SIGNED)
  const signedFrame = signedProto.sign(signedProto.serialize(build('HEARTBEAT', SAMPLES.HEARTBEAT), 4), 1, signedKey)
  const sysStatus = new MavLinkProtocolV2(1, 1).serialize(new common.SysStatus(), 5)  // id 1: not decoded by reckon
  const garbage = Buffer.from([0x00, 0x55, 0xaa, 0x13, 0x37, 0x42, 0x99, 0x01])

  const datagrams = [
    encode('HEARTBEAT', SAMPLES.HEARTBEAT, 0),
    garbage,
    encode('ATTITUDE', SAMPLES.ATTITUDE, 1),
    corrupted,
    encode('MANUAL_CONTROL', SAMPLES.MANUAL_CONTROL, 2),
    encode('ATTITUDE', SAMPLES.ATTITUDE, 6).subarray(0, 15),  // cut off
    signedFrame,
    sysStatus,
    encode('NAMED_VALUE_FLOAT', SAMPLES.NAMED_VALUE_FLOAT, 7),
    // garbage and two frames in one datagram
    Buffer.concat([garbage, encode('HEARTBEAT', SAMPLES.HEARTBEAT, 8), encode('MANUAL_CONTROL', SAMPLES.MANUAL_CONTROL, 9)]),
  ]
  for (const d of datagrams) { await send(d); await sleep(2) }
  const { code, out, err } = await listen
  tx.close()
  check(code === 0, `reckon link listen exits 0 (${code} ${err.trim()})`)
  let doc
  try { doc = JSON.parse(out) } catch (e) { check(false, 'listen prints one JSON document: ' + e.message); return }
  const want = [['HEARTBEAT', 0], ['ATTITUDE', 1], ['MANUAL_CONTROL', 2], ['NAMED_VALUE_FLOAT', 7], ['HEARTBEAT', 8],
    ['MANUAL_CONTROL', 9]]
  check(doc.messages.length === want.length, `${want.length} messages decoded (got ${doc.messages.length})`)
  want.forEach(([name, seq], i) => {
    const m = doc.messages[i]
    if (!m) return
    const cls = CLASSES[name]
    check(m.name === name && m.msgid === cls.MSG_ID && m.seq === seq && m.sysid === 1 && m.compid === 1,
      `message ${i}: ${name} msgid ${cls.MSG_ID} seq ${seq} sys 1 comp 1`)
    for (const f of cls.FIELDS) {
      const e = expected(cls, SAMPLES[name], f)
      check(m.fields[f.source] === e, `  ${name}.${f.source} = ${JSON.stringify(e)} (reckon ${JSON.stringify(m.fields[f.source])})`)
    }
  })
  const d = doc.dropped
  check(d.bad_crc === 1, `dropped.bad_crc = 1 (${d.bad_crc})`)
  check(d.truncated === 1, `dropped.truncated = 1 (${d.truncated})`)
  check(d.signed === 1, `dropped.signed = 1 (${d.signed})`)
  check(d.unknown_id === 1, `dropped.unknown_id = 1 (${d.unknown_id})`)
  check(d.garbage_bytes >= 2 * garbage.length, `dropped.garbage_bytes >= ${2 * garbage.length} (${d.garbage_bytes})`)
}

// ---- reckon encodes, node-mavlink decodes --------------------------------
function receiver() {
  const sock = dgram.createSocket('udp4')
  const packets = []
  const splitter = new MavLinkPacketSplitter()
  const parser = splitter.pipe(new MavLinkPacketParser())
  parser.on('data', p => packets.push(p))
  sock.on('message', buf => splitter.write(buf))
  return new Promise(resolve => sock.bind(0, '127.0.0.1', () => resolve({ sock, packets, port: sock.address().port })))
}

function decoded(packet) {
  const cls = BY_ID[packet.header.msgid]
  return cls ? { cls, data: packet.protocol.data(packet.payload, cls) } : null
}

async function reckonToNode() {
  console.log('# reckon link send -> node-mavlink')
  const rx = await receiver()
  for (const [name, values] of Object.entries(SAMPLES)) {
    const set = Object.entries(values).map(([k, v]) => `${k}=${v}`).join(',')
    const before = rx.packets.length
    const r = await run(['link', 'send', '--to', `127.0.0.1:${rx.port}`, '--message', name, '--set', set,
      '--count', '3', '--rate', '200', '--sysid', '7', '--compid', '42', '--seq', '254', '--json'])
    check(r.code === 0, `reckon link send ${name} exits 0 ${r.err.trim()}`)
    const end = Date.now() + 3000
    while (rx.packets.length < before + 3 && Date.now() < end) await sleep(10)
    const got = rx.packets.slice(before)
    check(got.length === 3, `node-mavlink decodes 3 ${name} frames (${got.length}, CRC checked by its splitter)`)
    got.forEach((p, i) => {
      const seq = (254 + i) % 256
      check(p.header.msgid === CLASSES[name].MSG_ID && p.header.seq === seq && p.header.sysid === 7 &&
        p.header.compid === 42, `  frame ${i}: msgid ${p.header.msgid} seq ${seq} sys 7 comp 42`)
    })
    const dec = got[0] && decoded(got[0])
    if (!dec) { check(false, `  ${name} decodable by node-mavlink`); continue }
    for (const f of dec.cls.FIELDS) {
      const e = expected(dec.cls, values, f)
      check(dec.data[f.name] === e, `  ${name}.${f.source} = ${JSON.stringify(e)} (node-mavlink ${dec.data[f.name]})`)
    }
  }
  rx.sock.close()
}

// ---- reckon-uav telemetry, decoded by node-mavlink ------------------------
async function uavToNode() {
  if (!UAV) return
  console.log('# reckon-uav -> node-mavlink, MANUAL_CONTROL from node-mavlink')
  const rx = await receiver()
  const uavPort = await freePort()
  const uav = spawn(UAV, ['--port', String(uavPort), '--to', `127.0.0.1:${rx.port}`, '--duration', '3', '--seed', '3'],
    { stdio: ['ignore', 'ignore', 'pipe'] })
  let uavErr = ''
  uav.stderr.on('data', d => { uavErr += d })
  const done = new Promise(r => uav.on('close', r))
  await waitBound(uavPort)
  const tx = dgram.createSocket('udp4')
  const t0 = Date.now()
  // TIMESYNC requests (tc1 = 0) addressed to system 1, and one to system 9,
  // which reckon-uav must not answer.
  const timesyncSent = []
  const proto = new MavLinkProtocolV2(255, 190)
  const timesyncRequest = (ts1, targetSystem) => {
    const m = new common.TimeSync()
    m.tc1 = 0n
    m.ts1 = ts1
    m.targetSystem = targetSystem
    m.targetComponent = 0
    return proto.serialize(m, 0)
  }
  const timesync = setInterval(() => {
    if (timesyncSent.length >= 5) return
    const ts1 = 9007199254740993n + BigInt(timesyncSent.length)  // beyond 2^53: exact only as int64
    timesyncSent.push(ts1)
    tx.send(timesyncRequest(ts1, 1), uavPort, '127.0.0.1')
    if (timesyncSent.length === 3) tx.send(timesyncRequest(77n, 9), uavPort, '127.0.0.1')
  }, 100)
  // Forward (nose-down) stick, x = +200 of 1000, from t = 1 s on.
  const stick = setInterval(() => {
    const x = Date.now() - t0 > 1000 ? 200 : 0
    tx.send(encode('MANUAL_CONTROL', { x, target: 1 }, 0, 255, 190), uavPort, '127.0.0.1')
  }, 20)
  const code = await done
  clearInterval(stick)
  clearInterval(timesync)
  tx.close()
  check(code === 0, `reckon-uav exits 0 ${uavErr.trim()}`)
  const answers = rx.packets.filter(p => p.header.msgid === common.TimeSync.MSG_ID)
    .map(p => ({ h: p.header, d: p.protocol.data(p.payload, common.TimeSync) }))
  check(answers.length === 5, `node-mavlink decodes 5 TIMESYNC answers, none to the request for system 9 (${answers.length})`)
  const attAll = rx.packets.map(decoded).filter(d => d && d.cls === common.Attitude).map(d => d.data.timeBootMs)
  answers.forEach((a, i) => {
    check(a.d.ts1 === timesyncSent[i] && a.d.targetSystem === 255 && a.d.targetComponent === 190 && a.h.sysid === 1,
      `  TIMESYNC ${i}: ts1 ${timesyncSent[i]} echoed, target 255/190 (${a.d.ts1} ${a.d.targetSystem}/${a.d.targetComponent})`)
    // tc1 is the clock of time_boot_ms: within a step (7.7 ms) of an ATTITUDE stamp.
    const ms = Number(a.d.tc1 / 1000000n)
    const near = Math.min(...attAll.map(t => Math.abs(t - ms)))
    check(a.d.tc1 > 0n && near <= 10, `  TIMESYNC ${i}: tc1 / 1e6 = ${ms} ms, ${near} ms from an ATTITUDE time_boot_ms`)
  })
  const att = rx.packets.map(decoded).filter(d => d && d.cls === common.Attitude).map(d => d.data)
  const aoa = rx.packets.map(decoded).filter(d => d && d.cls === common.NamedValueFloat && d.data.name === 'AOA')
  const hb = rx.packets.map(decoded).filter(d => d && d.cls === minimal.Heartbeat)
  const seconds = (att.at(-1)?.timeBootMs - att[0]?.timeBootMs) / 1000
  const rate = (att.length - 1) / seconds
  check(att.length > 100 && Math.abs(rate - 130) < 13, `ATTITUDE at 130 Hz (${att.length} frames, ${rate.toFixed(1)} Hz)`)
  check(aoa.length > 100, `NAMED_VALUE_FLOAT "AOA" with each ATTITUDE (${aoa.length})`)
  check(hb.length >= 2, `HEARTBEAT at 1 Hz (${hb.length})`)
  const pitchAt = s => att.filter(a => a.timeBootMs - att[0].timeBootMs < s * 1000).at(-1)?.pitch
  check(pitchAt(2.9) < pitchAt(1.0) - 0.01, `nose-down stick lowers pitch (${pitchAt(1.0)?.toFixed(4)} -> ${pitchAt(2.9)?.toFixed(4)} rad)`)
  rx.sock.close()
}

// ---- node-mavlink -> reckon link relay (100 ms) -> node-mavlink -----------
async function throughRelay() {
  console.log('# node-mavlink -> reckon link relay --delay 0.1 -> node-mavlink')
  const sentAt = new Map(), delays = []
  const rx = await receiver()
  rx.sock.on('message', buf => { const t = sentAt.get(buf[4]); if (t !== undefined) delays.push(Number(process.hrtime.bigint() - t) / 1e9) })
  const relayPort = await freePort()
  const relay = run(['link', 'relay', '--listen', String(relayPort), '--forward', `127.0.0.1:${rx.port}`,
    '--delay', '0.1', '--duration', '2', '--json'])
  await waitBound(relayPort)
  const tx = dgram.createSocket('udp4')
  for (let seq = 0; seq < 20; seq++) {
    sentAt.set(seq, process.hrtime.bigint())
    tx.send(encode('HEARTBEAT', SAMPLES.HEARTBEAT, seq), relayPort, '127.0.0.1')
    await sleep(20)
  }
  const { code, out, err } = await relay
  tx.close()
  rx.sock.close()
  check(code === 0, `reckon link relay exits 0 ${err.trim()}`)
  const stats = JSON.parse(out)
  check(stats.up.delivered === 20 && stats.up.lost === 0, `relay delivered 20 of 20 (${stats.up.delivered})`)
  check(rx.packets.length === 20, `node-mavlink decodes 20 relayed frames (${rx.packets.length})`)
  const mean = delays.reduce((a, b) => a + b, 0) / delays.length
  check(Math.min(...delays) >= 0.099 && mean < 0.13, `relayed delay 100 ms (min ${(1e3 * Math.min(...delays)).toFixed(1)} ms, mean ${(1e3 * mean).toFixed(1)} ms)`)
}

await nodeToReckon()
await reckonToNode()
await throughRelay()
await uavToNode()
console.log(failures ? `${failures} checks FAILED` : 'all checks passed')
process.exit(failures ? 1 : 0)
