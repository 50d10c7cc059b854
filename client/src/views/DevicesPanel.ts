import { ClockBodySchema, ThermometerBodySchema } from "../../../shared/api.js";
import { parseWith } from "../../../shared/validation.js";
import type { ApiClient } from "../ApiClient.js";
import { byId } from "../dom.js";
import { Notice } from "./Notice.js";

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
  private readonly abort = new AbortController();
  private readonly message: Notice;

  constructor(
    private readonly api: ApiClient,
    onUnauthorized: () => void,
  ) {
    this.message = new Notice(byId("devices-message", HTMLElement), onUnauthorized);
  }

  bind(): void {
    const { signal } = this.abort;
    this.thermometerForm.addEventListener("submit", (e) => this.onThermometer(e), { signal });
    this.clockForm.addEventListener("submit", (e) => this.onClock(e), { signal });
    this.linkButtonForm.addEventListener("submit", (e) => this.onLinkButton(e), { signal });
    this.message.clear();
  }

  unbind(): void {
    this.abort.abort();
  }

  private onThermometer(event: SubmitEvent): void {
    event.preventDefault();
    // The same schema the server checks, so a bad value is explained before it is sent.
    const body = parseWith(ThermometerBodySchema, { value: this.thermometerValue.valueAsNumber });
    if (!body.ok)
      return this.message.show(`Enter a temperature in °C from -60 to 100 (${body.error}).`, "error");
    const done = `Thermometer set to ${body.value.value} °C.`;
    void this.api.setThermometer(body.value).then((r) => this.message.report(r, done));
  }

  private onClock(event: SubmitEvent): void {
    event.preventDefault();
    const body = parseWith(ClockBodySchema, { time: this.clockValue.value });
    if (!body.ok) return this.message.show("Enter a time as HH:MM, for example 10:00.", "error");
    const done = `Clock set to ${body.value.time}.`;
    void this.api.setClock(body.value).then((r) => this.message.report(r, done));
  }

  private onLinkButton(event: SubmitEvent): void {
    event.preventDefault();
    const done = "Link button pressed: run `npm run hue:pair` within 30 s.";
    void this.api.pressLinkButton().then((r) => this.message.report(r, done));
  }
}
