import type { SessionInfo } from "../../../shared/api.js";
import type { ApiClient } from "../ApiClient.js";
import { byId, say } from "../dom.js";

/**
 * The login form. A wrong password and a rate-limit refusal (429) are both said on the page, in an
 * role="alert" element; after a 429 the button stays disabled, counting down the Retry-After seconds.
 */
export class LoginView {
  private readonly form = byId("login-form", HTMLFormElement);
  private readonly username = byId("username", HTMLInputElement);
  private readonly password = byId("password", HTMLInputElement);
  private readonly submit = byId("login-submit", HTMLButtonElement);
  private readonly error = byId("login-error", HTMLElement);
  private countdown: ReturnType<typeof setInterval> | undefined;

  constructor(
    private readonly api: ApiClient,
    private readonly onLoggedIn: (session: SessionInfo) => void,
  ) {
    this.form.addEventListener("submit", (event) => {
      event.preventDefault();
      void this.attempt();
    });
  }

  /** Show the form, optionally with a message (for example "your session has ended"). */
  open(message: string | null = null): void {
    this.password.value = "";
    say(this.error, message);
    (this.username.value === "" ? this.username : this.password).focus();
  }

  private async attempt(): Promise<void> {
    const username = this.username.value.trim();
    const password = this.password.value;
    if (username === "" || password === "") return say(this.error, "Enter your username and password.");
    this.submit.disabled = true;
    say(this.error, null);
    const result = await this.api.login(username, password);
    if (result.ok) {
      this.submit.disabled = false;
      this.password.value = "";
      return this.onLoggedIn(result.value);
    }
    if (result.status === 429) return this.waitOut(result.retryAfterS ?? 60);
    this.submit.disabled = false;
    say(this.error, result.status === 401 ? "Wrong username or password." : `Login failed: ${result.error}`);
    this.password.select();
  }

  private waitOut(seconds: number): void {
    clearInterval(this.countdown);
    let left = Math.max(1, Math.ceil(seconds));
    const tell = () => say(this.error, `Too many attempts, retry in ${left} s.`);
    tell();
    this.countdown = setInterval(() => {
      left--;
      if (left > 0) return tell();
      clearInterval(this.countdown);
      this.submit.disabled = false;
      say(this.error, "You can try again now.");
    }, 1000);
  }
}
