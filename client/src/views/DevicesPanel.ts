import { ClockBodySchema, ThermometerBodySchema } from "../../../shared/api.js";
import { parseWith } from "../../../shared/validation.js";
import type { ApiClient, ApiResult } from "../ApiClient.js";
import { byId, say } from "../dom.js";

/**
 * "Simulated devices": set the virtual thermometer and clock, to try the working conditions (R-TempKo,
 * R-TimeKo) by hand. These talk to the device simulators only; nothing here moves the robot.
 */
export class DevicesPanel {
  private readonly thermometerForm = byId("thermometer-form", HTMLFormElement);
  private readonly thermometerValue = byId("thermometer-value", HTMLInputElement);
  private readonly clockForm = byId("clock-form", HTMLFormElement);
  private readonly clockValue = byId("clock-value", HTMLInputElement);
  private readonly linkButtonForm = byId("linkbutton-form", HTMLFormElement);
  private readonly message = byId("devices-message", HTMLElement);
  private readonly abort = new AbortController();

  constructor(
    private readonly api: ApiClient,
    private readonly onUnauthorized: () => void,
  ) {}

  bind(): void {
    const { signal } = this.abort;
    this.thermometerForm.addEventListener("submit", (e) => this.onThermometer(e), { signal });
    this.clockForm.addEventListener("submit", (e) => this.onClock(e), { signal });
    this.linkButtonForm.addEventListener("submit", (e) => this.onLinkButton(e), { signal });
    say(this.message, null);
  }

  unbind(): void {
    this.abort.abort();
  }

  private onThermometer(event: SubmitEvent): void {
    event.preventDefault();
    // The same schema the server checks, so a bad value is explained before it is sent.
    const body = parseWith(ThermometerBodySchema, { value: this.thermometerValue.valueAsNumber });
    if (!body.ok) return this.show(`Enter a temperature in °C from -60 to 100 (${body.error}).`, "error");
    const done = `Thermometer set to ${body.value.value} °C.`;
    void this.api.setThermometer(body.value).then((r) => this.report(r, done));
  }

  private onClock(event: SubmitEvent): void {
    event.preventDefault();
    const body = parseWith(ClockBodySchema, { time: this.clockValue.value });
    if (!body.ok) return this.show("Enter a time as HH:MM, for example 10:00.", "error");
    const done = `Clock set to ${body.value.time}.`;
    void this.api.setClock(body.value).then((r) => this.report(r, done));
  }

  private onLinkButton(event: SubmitEvent): void {
    event.preventDefault();
    const done = "Link button pressed: run `npm run hue:pair` within 30 s.";
    void this.api.pressLinkButton().then((r) => this.report(r, done));
  }

  private report(result: ApiResult<unknown>, done: string): void {
    if (!result.ok && result.status === 401) return this.onUnauthorized();
    if (result.ok) this.show(done, "info");
    else this.show(`Not set: ${result.error}`, "error");
  }

  private show(text: string, kind: "info" | "error"): void {
    say(this.message, text);
    this.message.dataset.kind = kind;
  }
}
