<?xml version="1.0" encoding="UTF-8"?>
<!--
  The DDS-Security profile of one bench participant (bench.dds.security: on). The set-up copies
  this template into the security folder; per run the launcher writes one copy per participant
  into <run>/security/<name>.xml with @NAME@ (the participant, also its certificate's CN) and
  @KEYS@ (the security folder) filled in. The participant loads its base profile
  (bench.dds.participant_profile) and adds these properties: authentication builtin.PKI-DH,
  access control builtin.Access-Permissions, cryptography builtin.AES-GCM-GMAC.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="hgv_security_@NAME@">
      <rtps>
        <propertiesPolicy>
          <properties>
            <property><name>dds.sec.auth.plugin</name><value>builtin.PKI-DH</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_ca</name><value>file://@KEYS@/ca.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_certificate</name><value>file://@KEYS@/@NAME@.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.private_key</name><value>file://@KEYS@/@NAME@.key</value></property>
            <property><name>dds.sec.access.plugin</name><value>builtin.Access-Permissions</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions_ca</name><value>file://@KEYS@/ca.pem</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.governance</name><value>file://@KEYS@/governance.p7s</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions</name><value>file://@KEYS@/permissions.p7s</value></property>
            <property><name>dds.sec.crypto.plugin</name><value>builtin.AES-GCM-GMAC</value></property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
  </profiles>
</dds>
