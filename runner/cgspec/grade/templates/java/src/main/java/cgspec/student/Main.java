// The cgspec protocol driver (spec/protocol.md). Do not edit: your code goes in Ops.java.
//
// Reads one JSON message per line on stdin and answers on stdout, one line each, flushed.
// Arguments are decoded into the spec's types here (a missing or mistyped argument, or an
// unknown enum value, is answered invalid_argument before your method is called). Print
// debugging output to System.err: stdout is the protocol. An exception you do not catch ends
// the program; the runner reports it as a crash of that vector.
//
// While an op's method still throws Unsupported (the stub), the arguments the driver would
// reject are answered unsupported too, so an op you have not written scores nothing: the driver
// finds out by calling the method once with placeholder arguments.
package cgspec.student;

import cgspec.student.CgTypes.Image;
import cgspec.student.CgTypes.Point;
import cgspec.student.CgTypes.SpecError;
import cgspec.student.CgTypes.Unsupported;
import cgspec.student.CgTypes.Vec3;
import cgspec.student.CgTypes.Window;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.HashMap;
import java.util.Map;
import java.util.Set;

public final class Main {
    private static final ObjectMapper MAPPER = new ObjectMapper();

    static final class BadArgument extends RuntimeException {
        BadArgument(String message) { super(message); }
    }

    static double number(JsonNode v, String where) {
        if (v != null && v.isNumber()) return v.asDouble();
        if (v != null && v.isTextual()) {
            switch (v.asText()) {
                case "NaN": return Double.NaN;
                case "Infinity": return Double.POSITIVE_INFINITY;
                case "-Infinity": return Double.NEGATIVE_INFINITY;
                default: break;
            }
        }
        throw new BadArgument(where + ": expected a number");
    }

    static long integer(JsonNode v, String where) {
        if (v != null && v.isIntegralNumber() && v.canConvertToLong()) return v.asLong();
        throw new BadArgument(where + ": expected an integer");
    }

    static JsonNode arg(JsonNode a, String name) {
        JsonNode v = a.get(name);
        if (v == null) throw new BadArgument("missing argument " + name);
        return v;
    }

    static double asNumber(JsonNode a, String n) { return number(arg(a, n), n); }

    static long asInt(JsonNode a, String n) { return integer(arg(a, n), n); }

    static boolean asBool(JsonNode a, String n) {
        JsonNode v = arg(a, n);
        if (!v.isBoolean()) throw new BadArgument(n + ": expected true or false");
        return v.asBoolean();
    }

    static String asString(JsonNode a, String n, Set<String> allowed) {
        JsonNode v = arg(a, n);
        if (!v.isTextual()) throw new BadArgument(n + ": expected a string");
        if (!allowed.isEmpty() && !allowed.contains(v.asText())) throw new BadArgument(n + ": unknown value " + v.asText());
        return v.asText();
    }

    static double[] numbers(JsonNode a, String n, int count) {
        JsonNode v = arg(a, n);
        if (!v.isArray() || v.size() != count) throw new BadArgument(n + ": expected " + count + " numbers");
        double[] out = new double[count];
        for (int i = 0; i < count; i++) out[i] = number(v.get(i), n + "[" + i + "]");
        return out;
    }

    static Point asPoint(JsonNode a, String n) {
        double[] v = numbers(a, n, 2);
        return new Point(v[0], v[1]);
    }

    static Vec3 asVec3(JsonNode a, String n) {
        double[] v = numbers(a, n, 3);
        return new Vec3(v[0], v[1], v[2]);
    }

    static Window asWindow(JsonNode a, String n) {
        JsonNode v = arg(a, n);
        if (!v.isObject()) throw new BadArgument(n + ": expected an object xmin, ymin, xmax, ymax");
        return new Window(asNumber(v, "xmin"), asNumber(v, "ymin"), asNumber(v, "xmax"), asNumber(v, "ymax"));
    }

    static Image asImage(JsonNode a, String n) {
        JsonNode v = arg(a, n);
        if (!v.isObject()) throw new BadArgument(n + ": expected an image object");
        JsonNode px = arg(v, "pixels");
        if (!px.isArray()) throw new BadArgument(n + ".pixels: expected an array of integers");
        long[] pixels = new long[px.size()];
        for (int i = 0; i < pixels.length; i++) pixels[i] = integer(px.get(i), n + ".pixels");
        return new Image(asInt(v, "width"), asInt(v, "height"), asInt(v, "channels"), asInt(v, "maxval"), pixels);
    }

    static JsonNode asObject(JsonNode a, String n) {
        JsonNode v = arg(a, n);
        if (!v.isObject()) throw new BadArgument(n + ": expected an object");
        return v;
    }

    static JsonNode asJson(JsonNode a, String n) { return arg(a, n); }

    // generated from the op catalogue @@CATALOGUE_VERSION@@
    static final String[] OPS = {
@@OPS_LIST@@
    };

    static JsonNode dispatch(String op, JsonNode a) {
        switch (op) {
@@DISPATCH@@
            default: throw new Unsupported(op);
        }
    }

    static JsonNode probe(String op) {
        switch (op) {
@@PROBE@@
            default: throw new Unsupported(op);
        }
    }

    private static final Map<String, Boolean> KNOWN = new HashMap<>();

    static boolean isStub(String op) {
        return KNOWN.computeIfAbsent(op, o -> {
            try {
                probe(o);
                return false;
            } catch (Unsupported e) {
                return true;
            } catch (Throwable e) {
                return false;
            }
        });
    }

    public static void main(String[] argv) throws Exception {
        BufferedReader in = new BufferedReader(new InputStreamReader(System.in, StandardCharsets.UTF_8));
        PrintStream out = new PrintStream(new java.io.FileOutputStream(java.io.FileDescriptor.out), false, "UTF-8");
        String line;
        while ((line = in.readLine()) != null) {
            JsonNode msg = MAPPER.readTree(line);
            String type = msg.path("type").asText();
            ObjectNode reply = MAPPER.createObjectNode();
            if (type.equals("hello")) {
                reply.put("type", "hello").put("protocol", 1).put("name", "student").put("language", "java")
                     .put("version", "0.1.0");
                ArrayNode ops = reply.putArray("ops");
                for (String op : OPS) ops.add(op);
            } else if (type.equals("call")) {
                JsonNode id = msg.get("id");
                JsonNode args = msg.path("args");
                try {
                    if (!args.isObject()) throw new BadArgument("args is not an object");
                    JsonNode value = dispatch(msg.path("op").asText(), args);
                    reply.put("type", "result").set("id", id);
                    reply.set("value", value);
                } catch (BadArgument e) {
                    if (isStub(msg.path("op").asText())) {
                        reply.put("type", "unsupported").set("id", id);
                    } else {
                        reply.put("type", "error").set("id", id);
                        reply.put("code", "invalid_argument").put("message", e.getMessage());
                    }
                } catch (Unsupported e) {
                    reply.put("type", "unsupported").set("id", id);
                } catch (SpecError e) {
                    reply.put("type", "error").set("id", id);
                    reply.put("code", e.code).put("message", String.valueOf(e.getMessage()));
                    if (e.detail != null) reply.put("detail", e.detail);
                }
            } else if (type.equals("bye")) {
                return;
            } else {
                continue;
            }
            out.print(MAPPER.writeValueAsString(reply));
            out.print('\n');
            out.flush();
        }
    }
}
