// A Foxglove client test of wsdf-slamd's live view (daemon/live_view), with Foxglove's own client library
// (@foxglove/ws-protocol): checks the handshake (subprotocol choice, refusal), serverInfo, the advertised
// channels and their schemas against @foxglove/schemas, every received message against its JSON schema (ajv),
// and the services. Optionally measures how much later a pose reaches this client than a pose-socket client,
// and the pose-socket latency with slow Foxglove clients connected.
//
// Usage: node foxglove_client.js --url ws://127.0.0.1:PORT [--pose-socket PATH] [--seconds S] [--min-poses N]
//          [--slow-clients K] [--no-services] [--json OUT]
//        node foxglove_client.js --socket-only --pose-socket PATH [--seconds S] [--json OUT]  (baseline)
// Exit 0 = pass, 1 = fail. Prints one JSON summary line starting with "SUMMARY ".
"use strict";
const assert = require("assert");
const fs = require("fs");
const net = require("net");
const { performance } = require("perf_hooks");
const WebSocket = require("ws");
const Ajv = require("ajv");
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const foxgloveSchemas = require("@foxglove/schemas/jsonschema");

function parseArgs(argv) {
  const args = { url: "", poseSocket: "", seconds: 30, minPoses: 20, slowClients: 0, services: true, json: "",
                 socketOnly: false };
  for (let i = 2; i < argv.length; ++i) {
    const key = argv[i];
    const value = () => argv[++i];
    if (key === "--url") args.url = value();
    else if (key === "--pose-socket") args.poseSocket = value();
    else if (key === "--seconds") args.seconds = Number(value());
    else if (key === "--min-poses") args.minPoses = Number(value());
    else if (key === "--slow-clients") args.slowClients = Number(value());
    else if (key === "--no-services") args.services = false;
    else if (key === "--socket-only") args.socketOnly = true;
    else if (key === "--json") args.json = value();
    else throw new Error("unknown argument " + key);
  }
  if (!args.url && !args.socketOnly) throw new Error("--url is required");
  return args;
}

const nowMs = () => performance.timeOrigin + performance.now();  // CLOCK_REALTIME, sub-millisecond
const decoder = new TextDecoder();

function percentile(values, p) {
  if (values.length === 0) return null;
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.ceil((p / 100) * sorted.length) - 1)];
}

function summarise(values) {
  return { samples: values.length, p50_ms: percentile(values, 50), p99_ms: percentile(values, 99),
           max_ms: values.length ? Math.max(...values) : null };
}

/// Opens a raw WebSocket offering `protocols`; resolves with the chosen protocol or the HTTP status refusing it.
function handshake(url, protocols) {
  return new Promise((resolve) => {
    const ws = new WebSocket(url, protocols);
    ws.on("open", () => { const chosen = ws.protocol; ws.close(); resolve({ chosen }); });
    ws.on("unexpected-response", (request, response) => { resolve({ status: response.statusCode }); request.destroy(); });
    ws.on("error", (error) => resolve({ error: String(error) }));
  });
}

/// A pose-socket client (NDJSON over the daemon's Unix socket, docs/PROTOCOL.md) recording arrival times.
function poseSocketClient(path, onPose) {
  const socket = net.createConnection(path);
  let buffer = "";
  socket.on("data", (chunk) => {
    buffer += chunk.toString();
    let newline;
    while ((newline = buffer.indexOf("\n")) >= 0) {
      const line = buffer.slice(0, newline);
      buffer = buffer.slice(newline + 1);
      const message = JSON.parse(line);
      // The stamp as text: ns since 1970 do not fit a double exactly.
      const stamp = /"sensor_stamp_ns":(\d+)/.exec(line);
      if (message.class === "POSE" && stamp) onPose(message, stamp[1], nowMs());
    }
  });
  socket.on("connect", () => socket.write(JSON.stringify({ request: "subscribe", rate_hz: 0 }) + "\n"));
  return socket;
}

/// A client that subscribes to every channel and then stops reading: the server must not wait for it.
function slowClient(url) {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  ws.on("message", (data, isBinary) => {
    if (isBinary) return;
    const message = JSON.parse(data.toString());
    if (message.op !== "advertise") return;
    ws.send(JSON.stringify({ op: "subscribe",
                             subscriptions: message.channels.map((c, i) => ({ id: i + 1, channelId: c.id })) }));
    setTimeout(() => ws._socket.pause(), 200);  // Stop reading: the kernel buffers fill, then the server's.
  });
  ws.on("error", () => {});
  return ws;
}

/// Only the pose-socket latency (no live-view client at all), for the baseline of the measurements.
async function socketOnly(args) {
  const latency = [];
  const socket = poseSocketClient(args.poseSocket, (pose, stamp, arrival) => latency.push(arrival - pose.host_stamp_ns / 1e6));
  await new Promise((r) => setTimeout(r, args.seconds * 1000));
  socket.destroy();
  const summary = { socket_latency_ms: summarise(latency), foxglove_minus_socket_ms: summarise([]), failures: [] };
  console.log("SUMMARY " + JSON.stringify(summary));
  if (args.json) fs.writeFileSync(args.json, JSON.stringify(summary, null, 1));
  process.exit(0);
}

async function main() {
  const args = parseArgs(process.argv);
  if (args.socketOnly) return socketOnly(args);
  const failures = [];
  const check = (condition, message) => { if (!condition) failures.push(message); };

  // Handshake: the subprotocol the client offered is answered; neither is refused.
  const v1 = await handshake(args.url, ["foxglove.websocket.v1"]);
  check(v1.chosen === "foxglove.websocket.v1", "foxglove.websocket.v1 offered, got " + JSON.stringify(v1));
  const sdk = await handshake(args.url, ["foxglove.sdk.v1"]);
  check(sdk.chosen === "foxglove.sdk.v1", "foxglove.sdk.v1 offered, got " + JSON.stringify(sdk));
  const both = await handshake(args.url, ["foxglove.sdk.v1", "foxglove.websocket.v1"]);
  check(both.chosen === "foxglove.sdk.v1", "both offered (sdk first), got " + JSON.stringify(both));
  const other = await handshake(args.url, ["mqtt"]);
  check(other.status === 400, "a handshake offering neither must be refused with 400, got " + JSON.stringify(other));

  const slow = [];
  for (let i = 0; i < args.slowClients; ++i) slow.push(slowClient(args.url));

  const ajv = new Ajv({ strict: false, allErrors: true });
  const client = new FoxgloveClient({ ws: new WebSocket(args.url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
  const channelsById = new Map(), validators = new Map(), topicBySubscription = new Map();
  const counts = {}, invalid = [], foxArrival = new Map(), sockArrival = new Map(), socketLatency = [];
  const tfFrames = new Set();
  let serverInfo = null, services = new Map(), serviceResults = {}, nextCall = 1, pendingCalls = new Map();

  client.on("serverInfo", (info) => { serverInfo = info; });
  client.on("error", (error) => failures.push("client error: " + error));
  client.on("advertise", (channels) => {
    for (const channel of channels) {
      channelsById.set(channel.id, channel);
      check(channel.encoding === "json", channel.topic + ": encoding " + channel.encoding);
      check(channel.schemaEncoding === "jsonschema", channel.topic + ": schemaEncoding " + channel.schemaEncoding);
      const schema = JSON.parse(channel.schema);
      if (channel.schemaName.startsWith("foxglove.")) {
        const reference = foxgloveSchemas[channel.schemaName.slice("foxglove.".length)];
        check(reference !== undefined, channel.topic + ": unknown Foxglove schema " + channel.schemaName);
        if (reference) {
          try { assert.deepStrictEqual(schema, reference); } catch (e) {
            failures.push(channel.topic + ": advertised schema differs from @foxglove/schemas " + channel.schemaName);
          }
        }
      }
      validators.set(channel.id, ajv.compile(schema));
      topicBySubscription.set(client.subscribe(channel.id), channel);
    }
  });
  client.on("advertiseServices", (list) => { for (const s of list) services.set(s.name, s); });
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const arrival = nowMs();
    const channel = topicBySubscription.get(subscriptionId);
    if (!channel) { failures.push("message for unknown subscription " + subscriptionId); return; }
    const message = JSON.parse(decoder.decode(data));
    counts[channel.topic] = (counts[channel.topic] || 0) + 1;
    const validate = validators.get(channel.id);
    if (!validate(message) && invalid.length < 5) invalid.push(channel.topic + ": " + ajv.errorsText(validate.errors));
    if (channel.topic === "/pose") foxArrival.set(timestamp.toString(), arrival);
    if (channel.topic === "/tf") tfFrames.add(message.parent_frame_id + "->" + message.child_frame_id);
    if (channel.topic === "/map") {
      const bytes = Buffer.from(message.data, "base64");
      check(bytes.length % message.row_stride === 0 && bytes.length >= message.row_stride,
            "/map: " + bytes.length + " data bytes for row_stride " + message.row_stride);
    }
  });
  const callService = (name, request) => new Promise((resolve) => {
    const service = services.get(name);
    if (!service) { resolve({ error: "not advertised" }); return; }
    const callId = nextCall++;
    pendingCalls.set(callId, resolve);
    const body = Buffer.from(JSON.stringify(request));  // May be a slice of Node's shared pool.
    client.sendServiceCallRequest({ serviceId: service.id, callId, encoding: "json",
                                    data: new DataView(body.buffer, body.byteOffset, body.byteLength) });
    setTimeout(() => { if (pendingCalls.delete(callId)) resolve({ error: "timeout" }); }, 20000);
  });
  const settle = (callId, result) => { const r = pendingCalls.get(callId); if (r) { pendingCalls.delete(callId); r(result); } };
  client.on("serviceCallResponse", (r) => settle(r.callId, { ok: JSON.parse(decoder.decode(r.data)) }));
  client.on("serviceCallFailure", (r) => settle(r.callId, { failure: r.message }));

  let poseSocket = null;
  if (args.poseSocket) {
    poseSocket = poseSocketClient(args.poseSocket, (pose, stamp, arrival) => {
      sockArrival.set(stamp, arrival);
      socketLatency.push(arrival - pose.host_stamp_ns / 1e6);
    });
  }

  const start = Date.now();
  const done = () => (counts["/pose"] || 0) >= args.minPoses && counts["/map"] && counts["/trajectory"] &&
                     counts["/status"] && counts["/scan"] && tfFrames.size >= 2;
  while (Date.now() - start < args.seconds * 1000 && !(done() && !args.poseSocket)) {
    await new Promise((r) => setTimeout(r, 100));
  }
  if (args.services) {
    serviceResults.relocalise = await callService("/relocalise", {});
    serviceResults.set_pose_bad = await callService("/set_pose", { x: 1 });
    serviceResults.save_map = await callService("/save_map", { name: "foxglove_test" });
    serviceResults.save_map_bad = await callService("/save_map", { name: "../etc" });
    serviceResults.set_pose = await callService("/set_pose", { x: 1.5, y: -0.5, yaw: 0.25 });
  }

  check(serverInfo && serverInfo.name === "wsdf-slamd", "serverInfo: " + JSON.stringify(serverInfo));
  check(serverInfo && serverInfo.capabilities.includes("services"), "serverInfo lacks the services capability");
  const topics = [...channelsById.values()].map((c) => c.topic).sort();
  check(JSON.stringify(topics) === JSON.stringify(["/map", "/pose", "/scan", "/status", "/tf", "/trajectory"]),
        "advertised topics " + topics);
  check(done(), "not every channel delivered in " + args.seconds + " s: " + JSON.stringify(counts) +
        " tf " + [...tfFrames]);
  check(tfFrames.has("map->odom") && tfFrames.has("odom->base_link"), "/tf frames " + [...tfFrames]);
  check(invalid.length === 0, "messages failing their schema: " + invalid.join("; "));
  if (args.services) {
    // The daemon's own answer either way (it refuses while no saved map is loaded).
    const relocalise = serviceResults.relocalise;
    check((relocalise.ok && relocalise.ok.ok === true) ||
          (relocalise.failure && /relocalis/.test(relocalise.failure)), "relocalise: " + JSON.stringify(relocalise));
    check(serviceResults.set_pose.ok && serviceResults.set_pose.ok.ok === true,
          "set_pose: " + JSON.stringify(serviceResults.set_pose));
    check(serviceResults.set_pose_bad.failure !== undefined, "set_pose {x:1}: " + JSON.stringify(serviceResults.set_pose_bad));
    check(serviceResults.save_map.ok && serviceResults.save_map.ok.ok === true, "save_map: " + JSON.stringify(serviceResults.save_map));
    check(serviceResults.save_map_bad.failure !== undefined, "save_map ../etc: " + JSON.stringify(serviceResults.save_map_bad));
  }

  const foxVsSocket = [];
  for (const [stamp, t] of foxArrival) if (sockArrival.has(stamp)) foxVsSocket.push(t - sockArrival.get(stamp));
  const summary = { counts, tf: [...tfFrames], services: serviceResults,
                    foxglove_minus_socket_ms: summarise(foxVsSocket),
                    socket_latency_ms: summarise(socketLatency), slow_clients: args.slowClients, failures };
  console.log("SUMMARY " + JSON.stringify(summary));
  if (args.json) fs.writeFileSync(args.json, JSON.stringify(summary, null, 1));
  for (const s of slow) s.terminate();
  if (poseSocket) poseSocket.destroy();
  client.close();
  if (failures.length) {
    for (const f of failures) console.log("FAIL: " + f);
    process.exit(1);
  }
  console.log("PASS");
  process.exit(0);
}

main().catch((error) => { console.log("FAIL: " + (error.stack || error)); process.exit(1); });
