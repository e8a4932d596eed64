// Client for the Foxglove WebSocket protocol (foxglove.websocket.v1), JSON
// message encoding only. It owns the socket, the reconnect timer and the
// channel <-> subscription bookkeeping; callers just register per-topic
// handlers and get parsed payloads.

const SUBPROTOCOL = 'foxglove.websocket.v1';
const OP_MESSAGE_DATA = 0x01;
const RECONNECT_MS = 2000;

export class FoxgloveClient {
  /**
   * @param {string} url  ws:// URL of the server.
   * @param {object} opts
   *   topics: { [topic]: (payload, channel, timestampNs:BigInt) => void }
   *   onStatus(connected:boolean), onServerInfo(info), onBinary(bytes)
   */
  constructor(url, opts = {}) {
    this.url = url;
    this.topics = opts.topics || {};
    this.onStatus = opts.onStatus || (() => {});
    this.onServerInfo = opts.onServerInfo || (() => {});
    this.onBinary = opts.onBinary || (() => {});
    this.ws = null;
    this.connected = false;
    this.serverInfo = null;
    this.channels = new Map();      // channelId -> channel (advertised)
    this.subsByChannel = new Map(); // channelId -> subscription id
    this.channelBySub = new Map();  // subscription id -> channel
    this.nextSubId = 1;
    this.decoder = new TextDecoder();
    this.reconnectTimer = null;
  }

  start() {
    this._connect();
  }

  /** Sends a JSON text frame (e.g. the icosa.* playback ops). */
  send(obj) {
    if (!this.ws || this.ws.readyState !== WebSocket.OPEN) return false;
    this.ws.send(JSON.stringify(obj));
    return true;
  }

  _connect() {
    this.reconnectTimer = null;
    let ws;
    try {
      ws = new WebSocket(this.url, [SUBPROTOCOL]);
    } catch (err) {
      console.warn('icosa viewer: cannot open', this.url, err);
      this._scheduleReconnect();
      return;
    }
    // Binary frames as ArrayBuffer so DataView works without a Blob round trip.
    ws.binaryType = 'arraybuffer';
    this.ws = ws;
    ws.onopen = () => {
      this.connected = true;
      this.onStatus(true);
    };
    ws.onclose = () => {
      const was = this.connected;
      this.connected = false;
      this._resetChannels();
      if (this.ws === ws) this.ws = null;
      if (was) this.onStatus(false);
      this._scheduleReconnect();
    };
    // An error is always followed by close, which schedules the reconnect.
    ws.onerror = () => {};
    ws.onmessage = (ev) => {
      if (typeof ev.data === 'string') this._onText(ev.data);
      else this._onBinary(ev.data);
    };
  }

  _scheduleReconnect() {
    if (this.reconnectTimer === null) {
      this.reconnectTimer = setTimeout(() => this._connect(), RECONNECT_MS);
    }
  }

  // Subscriptions do not survive a reconnect: the server forgets them.
  _resetChannels() {
    this.channels.clear();
    this.subsByChannel.clear();
    this.channelBySub.clear();
  }

  _onText(text) {
    let msg;
    try {
      msg = JSON.parse(text);
    } catch (err) {
      console.warn('icosa viewer: bad JSON from server', err);
      return;
    }
    switch (msg.op) {
      case 'serverInfo':
        this.serverInfo = msg;
        this.onServerInfo(msg);
        break;
      case 'advertise':
        this._onAdvertise(msg.channels || []);
        break;
      case 'unadvertise':
        this._onUnadvertise(msg.channelIds || []);
        break;
      case 'status':
        // level 0 info, 1 warning, 2 error
        (msg.level >= 2 ? console.error : console.log)('server status:', msg.message);
        break;
      default:
        break; // removeStatus, parameterValues, ... are not used here
    }
  }

  _onAdvertise(channels) {
    const subscriptions = [];
    for (const ch of channels) {
      // A re-advertised id replaces the old channel; drop its subscription.
      if (this.channels.has(ch.id)) this._onUnadvertise([ch.id], false);
      this.channels.set(ch.id, ch);
      if (!this.topics[ch.topic]) continue;
      if (ch.encoding && ch.encoding !== 'json') {
        console.warn('icosa viewer: skipping', ch.topic, 'with encoding', ch.encoding);
        continue;
      }
      const id = this.nextSubId++;
      this.subsByChannel.set(ch.id, id);
      this.channelBySub.set(id, ch);
      subscriptions.push({ id, channelId: ch.id });
    }
    if (subscriptions.length) this.send({ op: 'subscribe', subscriptions });
  }

  _onUnadvertise(channelIds, tellServer = true) {
    const ids = [];
    for (const cid of channelIds) {
      const sub = this.subsByChannel.get(cid);
      if (sub !== undefined) {
        ids.push(sub);
        this.subsByChannel.delete(cid);
        this.channelBySub.delete(sub);
      }
      this.channels.delete(cid);
    }
    if (tellServer && ids.length) this.send({ op: 'unsubscribe', subscriptionIds: ids });
  }

  _onBinary(buf) {
    this.onBinary(buf.byteLength);
    if (buf.byteLength < 13) return;
    const view = new DataView(buf);
    if (view.getUint8(0) !== OP_MESSAGE_DATA) return; // other binary ops unused
    const subId = view.getUint32(1, true);
    // ns timestamps exceed 2^53, so keep them exact as BigInt.
    const timestampNs = view.getBigUint64(5, true);
    const channel = this.channelBySub.get(subId);
    if (!channel) return; // late message for a dropped subscription
    const handler = this.topics[channel.topic];
    if (!handler) return;
    let payload;
    try {
      payload = JSON.parse(this.decoder.decode(new Uint8Array(buf, 13)));
    } catch (err) {
      console.warn('icosa viewer: bad payload on', channel.topic, err);
      return;
    }
    try {
      handler(payload, channel, timestampNs);
    } catch (err) {
      console.error('icosa viewer: handler for', channel.topic, 'failed', err);
    }
  }
}
